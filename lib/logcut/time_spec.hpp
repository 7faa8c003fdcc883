#pragma once
// Times and durations on the command line.
//
//   durations:  1s, 500ms, 250us, 10ns, 2m, 1.5h, 1m30s, or a bare number of seconds
//   times:      +12.5s / +1m (relative to the first message of the log),
//               1700000000.25 (Unix seconds),
//               2026-07-10T14:03:22.5Z, 2026-07-10 14:03:22+02:00 (ISO 8601; no zone = UTC)
#include <cstdint>
#include <string>
#include <string_view>

namespace sslkit::logcut {

// Throws UsageError on a malformed duration.
std::int64_t parse_duration_ns(std::string_view text);

struct TimeSpec {
  bool relative = false;  // ns is an offset from the log start
  std::int64_t ns = 0;    // Unix ns, or the offset
  // The absolute time, given the log start.
  std::int64_t resolve(std::int64_t log_start_ns) const { return relative ? log_start_ns + ns : ns; }
};
// Throws UsageError on a malformed time.
TimeSpec parse_time_spec(std::string_view text);

// Unix ns -> "2026-07-10T14:03:22.500Z" (milliseconds, UTC).
std::string format_iso_time(std::int64_t unix_ns);
// ns -> "12.500 s" style seconds with 3 decimals.
std::string format_seconds(std::int64_t ns);

}  // namespace sslkit::logcut
