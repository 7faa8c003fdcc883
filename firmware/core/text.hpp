// Fixed-capacity text building without printf (newlib's float printf costs
// about 20 KB of flash). Truncates silently at capacity; always 0-terminated.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fw {

class Text {
 public:
  Text(char* buf, std::size_t cap) : buf_(buf), cap_(cap) { clear(); }
  Text& str(const char* s);
  Text& chr(char c);
  Text& i32(std::int32_t v);
  Text& u32(std::uint32_t v);
  Text& hex8(std::uint8_t v);
  // Fixed point: value rounded to `decimals` digits (0..4).
  Text& fixed(float v, int decimals);
  void clear() { len_ = 0; if (cap_) buf_[0] = '\0'; }
  const char* c_str() const { return buf_; }
  std::size_t size() const { return len_; }

 private:
  char* buf_;
  std::size_t cap_;
  std::size_t len_ = 0;
};

template <std::size_t N>
class TextBuf : public Text {
 public:
  TextBuf() : Text(storage_, N) {}
  TextBuf(const TextBuf&) = delete;
  TextBuf& operator=(const TextBuf&) = delete;

 private:
  char storage_[N];
};

// Parses a decimal integer (optional sign); false on anything else.
bool parse_int(const char* s, std::int32_t* out);
bool str_eq(const char* a, const char* b);

}  // namespace fw
