#include "text.hpp"

namespace fw {

Text& Text::chr(char c) {
  if (len_ + 1 < cap_) {
    buf_[len_++] = c;
    buf_[len_] = '\0';
  }
  return *this;
}

Text& Text::str(const char* s) {
  while (*s) chr(*s++);
  return *this;
}

Text& Text::u32(std::uint32_t v) {
  char tmp[10];
  int n = 0;
  do {
    tmp[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v);
  while (n) chr(tmp[--n]);
  return *this;
}

Text& Text::i32(std::int32_t v) {
  if (v < 0) {
    chr('-');
    return u32(0u - static_cast<std::uint32_t>(v));
  }
  return u32(static_cast<std::uint32_t>(v));
}

Text& Text::hex8(std::uint8_t v) {
  const char* d = "0123456789abcdef";
  chr(d[v >> 4]);
  return chr(d[v & 15]);
}

Text& Text::fixed(float v, int decimals) {
  if (!(v == v)) return str("nan");
  if (decimals < 0) decimals = 0;
  if (decimals > 4) decimals = 4;
  std::uint32_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const bool neg = v < 0.0f;
  float a = neg ? -v : v;
  if (a > 2.0e9f / static_cast<float>(scale)) return str(neg ? "-big" : "big");
  const auto scaled = static_cast<std::uint32_t>(a * static_cast<float>(scale) + 0.5f);
  if (neg && scaled != 0) chr('-');
  u32(scaled / scale);
  if (decimals) {
    chr('.');
    std::uint32_t frac = scaled % scale;
    for (std::uint32_t d = scale / 10; d; d /= 10) {
      chr(static_cast<char>('0' + frac / d));
      frac %= d;
    }
  }
  return *this;
}

bool parse_int(const char* s, std::int32_t* out) {
  bool neg = false;
  if (*s == '-' || *s == '+') neg = *s++ == '-';
  if (!*s) return false;
  std::int64_t v = 0;
  for (; *s; ++s) {
    if (*s < '0' || *s > '9') return false;
    v = v * 10 + (*s - '0');
    if (v > 2147483647) return false;
  }
  *out = static_cast<std::int32_t>(neg ? -v : v);
  return true;
}

bool str_eq(const char* a, const char* b) {
  while (*a && *a == *b) ++a, ++b;
  return *a == *b;
}

}  // namespace fw
