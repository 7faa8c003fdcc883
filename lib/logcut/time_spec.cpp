#include "logcut/time_spec.hpp"

#include <cctype>
#include <cstdio>
#include <limits>

#include "core/error.hpp"

namespace sslkit::logcut {
namespace {

// Exact arithmetic for ns values with 9 decimals of headroom.
__extension__ typedef __int128 i128;

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Parses "123.456" at s[pos...] as an exact rational in units of 1e-9 of the unit,
// i.e. returns value * 1e9 (rounded down past 9 decimals). False if no digits.
bool parse_decimal_e9(std::string_view s, std::size_t& pos, i128& out_e9) {
  i128 whole = 0;
  std::size_t start = pos;
  while (pos < s.size() && is_digit(s[pos])) {
    whole = whole * 10 + (s[pos] - '0');
    if (whole > static_cast<i128>(1) << 80) return false;
    ++pos;
  }
  i128 frac = 0;
  int digits = 0;
  if (pos < s.size() && s[pos] == '.') {
    ++pos;
    while (pos < s.size() && is_digit(s[pos])) {
      if (digits < 9) {
        frac = frac * 10 + (s[pos] - '0');
        ++digits;
      }
      ++pos;
    }
  }
  if (pos == start || (pos == start + 1 && s[start] == '.')) return false;
  for (int i = digits; i < 9; ++i) frac *= 10;
  out_e9 = whole * 1000000000 + frac;
  return true;
}

std::int64_t checked(i128 v, std::string_view text) {
  if (v > std::numeric_limits<std::int64_t>::max() || v < std::numeric_limits<std::int64_t>::min())
    throw UsageError("time out of range: '" + std::string(text) + "'");
  return static_cast<std::int64_t>(v);
}

// Days since 1970-01-01 of a proleptic Gregorian date (civil-from-days inverse).
std::int64_t days_from_civil(std::int64_t y, unsigned m, unsigned d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

bool read_int(std::string_view s, std::size_t& pos, int ndigits, int& out) {
  out = 0;
  for (int i = 0; i < ndigits; ++i) {
    if (pos >= s.size() || !is_digit(s[pos])) return false;
    out = out * 10 + (s[pos++] - '0');
  }
  return true;
}

std::int64_t parse_iso(std::string_view s) {
  auto bad = [&]() -> UsageError {
    return UsageError("malformed ISO time '" + std::string(s) +
                      "' (expected YYYY-MM-DDTHH:MM:SS[.fff][Z|+HH:MM])");
  };
  std::size_t p = 0;
  int y, mo, d, h = 0, mi = 0;
  if (!read_int(s, p, 4, y) || p >= s.size() || s[p++] != '-' || !read_int(s, p, 2, mo) ||
      p >= s.size() || s[p++] != '-' || !read_int(s, p, 2, d))
    throw bad();
  if (mo < 1 || mo > 12 || d < 1 || d > 31) throw bad();
  i128 sec_e9 = 0;
  if (p < s.size() && (s[p] == 'T' || s[p] == 't' || s[p] == ' ')) {
    ++p;
    if (!read_int(s, p, 2, h) || p >= s.size() || s[p++] != ':' || !read_int(s, p, 2, mi)) throw bad();
    if (p < s.size() && s[p] == ':') {
      ++p;
      if (!parse_decimal_e9(s, p, sec_e9)) throw bad();
    }
    if (h > 23 || mi > 59 || sec_e9 >= static_cast<i128>(61) * 1000000000) throw bad();
  }
  std::int64_t offset_s = 0;
  if (p < s.size()) {
    if (s[p] == 'Z' || s[p] == 'z') {
      ++p;
    } else if (s[p] == '+' || s[p] == '-') {
      int sign = s[p++] == '-' ? -1 : 1;
      int oh, om = 0;
      if (!read_int(s, p, 2, oh)) throw bad();
      if (p < s.size() && s[p] == ':') ++p;
      if (p < s.size() && !read_int(s, p, 2, om)) throw bad();
      offset_s = sign * (oh * 3600 + om * 60);
    }
  }
  if (p != s.size()) throw bad();
  std::int64_t secs = days_from_civil(y, static_cast<unsigned>(mo), static_cast<unsigned>(d)) * 86400 +
                      h * 3600 + mi * 60 - offset_s;
  return checked(static_cast<i128>(secs) * 1000000000 + sec_e9, s);
}

}  // namespace

std::int64_t parse_duration_ns(std::string_view text) {
  auto bad = [&]() -> UsageError {
    return UsageError("malformed duration '" + std::string(text) +
                      "' (expected e.g. 1s, 500ms, 250us, 2m, 1.5h, 1m30s)");
  };
  if (text.empty()) throw bad();
  std::size_t p = 0;
  i128 total = 0;
  bool any = false;
  while (p < text.size()) {
    i128 v;
    if (!parse_decimal_e9(text, p, v)) throw bad();
    std::size_t u = p;
    while (p < text.size() && std::isalpha(static_cast<unsigned char>(text[p]))) ++p;
    std::string_view unit = text.substr(u, p - u);
    // v is value * 1e9; scale to ns.
    if (unit.empty() || unit == "s") total += v;
    else if (unit == "ms") total += v / 1000;
    else if (unit == "us") total += v / 1000000;
    else if (unit == "ns") total += v / 1000000000;
    else if (unit == "m" || unit == "min") total += v * 60;
    else if (unit == "h") total += v * 3600;
    else throw bad();
    any = true;
    if (unit.empty() && p < text.size()) throw bad();  // "5 3s"
    if (total > std::numeric_limits<std::int64_t>::max()) throw bad();
  }
  if (!any) throw bad();
  return static_cast<std::int64_t>(total);
}

TimeSpec parse_time_spec(std::string_view text) {
  TimeSpec t;
  if (text.empty()) throw UsageError("empty time");
  if (text[0] == '+') {
    t.relative = true;
    t.ns = parse_duration_ns(text.substr(1));
    return t;
  }
  if (text.size() >= 10 && text[4] == '-' && is_digit(text[0])) {
    t.ns = parse_iso(text);
    return t;
  }
  std::size_t p = 0;
  i128 v;
  if (!parse_decimal_e9(text, p, v) || (p != text.size() && text.substr(p) != "s"))
    throw UsageError("malformed time '" + std::string(text) +
                     "' (expected +12.5s, Unix seconds such as 1700000000.25, or an ISO time "
                     "such as 2026-07-10T14:03:22Z)");
  t.ns = checked(v, text);
  return t;
}

std::string format_iso_time(std::int64_t unix_ns) {
  std::int64_t ms_total = unix_ns >= 0 ? unix_ns / 1000000 : -((-unix_ns + 999999) / 1000000);
  std::int64_t days = ms_total >= 0 ? ms_total / 86400000 : -((-ms_total + 86399999) / 86400000);
  std::int64_t ms_of_day = ms_total - days * 86400000;
  // civil_from_days
  std::int64_t z = days + 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  std::int64_t y = static_cast<std::int64_t>(yoe) + era * 400;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  const unsigned d = doy - (153 * mp + 2) / 5 + 1;
  const unsigned m = mp < 10 ? mp + 3 : mp - 9;
  y += m <= 2;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02lld:%02lld:%02lld.%03lldZ",
                static_cast<long long>(y), m, d, static_cast<long long>(ms_of_day / 3600000),
                static_cast<long long>(ms_of_day / 60000 % 60),
                static_cast<long long>(ms_of_day / 1000 % 60), static_cast<long long>(ms_of_day % 1000));
  return buf;
}

std::string format_seconds(std::int64_t ns) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3f s", static_cast<double>(ns) * 1e-9);
  return buf;
}

}  // namespace sslkit::logcut
