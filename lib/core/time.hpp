#pragma once
// Time units at the boundaries: log ns, referee us, vision s. Inside: double s or int64 ns.
#include <chrono>
#include <cstdint>

namespace sslkit {

inline std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}
inline std::int64_t monotonic_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
constexpr double ns_to_s(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }
constexpr std::int64_t s_to_ns(double s) { return static_cast<std::int64_t>(s * 1e9 + (s >= 0 ? 0.5 : -0.5)); }
constexpr double us_to_s(std::int64_t us) { return static_cast<double>(us) * 1e-6; }
constexpr std::int64_t s_to_us(double s) { return static_cast<std::int64_t>(s * 1e6 + (s >= 0 ? 0.5 : -0.5)); }

}  // namespace sslkit
