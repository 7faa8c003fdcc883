#pragma once
// One record of an SSL log file (the official container, docs/PROTOCOLS-NOTES.md).
#include <cstdint>
#include <string>

namespace sslkit {

enum class LogType : std::int32_t {
  kBlank = 0,
  kUnknown = 1,
  kVision2010 = 2,   // legacy wrapper
  kRefbox2013 = 3,   // Referee
  kVision2014 = 4,   // SSL_WrapperPacket
  kTracker2020 = 5,  // TrackerWrapperPacket
  kIndex2021 = 6,    // index, always last
};

struct LogRecord {
  std::int64_t t_ns = 0;     // receiver timestamp [ns, Unix]
  std::int32_t type = 0;     // LogType value (others are kept as they are)
  std::string payload;       // raw protobuf bytes
  std::uint64_t offset = 0;  // byte offset of the record header in the (uncompressed) file
};

}  // namespace sslkit
