#pragma once
// The unit that flows through the cutter, the merger and `info`: one log record,
// and, when it came from a stream envelope, the envelope itself (kept verbatim so
// envelope -> envelope conversion is lossless).
#include <memory>

#include "io/log_record.hpp"

namespace sslkit {
class Envelope;
}

namespace sslkit::logcut {

// Log record types as the int32 the container stores (LogRecord::type).
inline constexpr int kRefereeType = static_cast<int>(LogType::kRefbox2013);
inline constexpr int kIndexType = static_cast<int>(LogType::kIndex2021);
inline constexpr int kVisionType = static_cast<int>(LogType::kVision2014);
inline constexpr int kLegacyType = static_cast<int>(LogType::kVision2010);


struct Item {
  // t_ns; type: a log type, or a kind from names.hpp (kKindWorld, ...) for envelope
  // payloads without one; payload: the message bytes as a log would hold them;
  // offset: byte offset in its input (for messages).
  LogRecord rec;
  int input = 0;                           // index of the input it came from
  std::uint64_t seq = 0;                   // record number within its input (from 0)
  std::shared_ptr<const Envelope> env;     // set for stream-envelope inputs
};

// A stream of items in time order. next() reuses the buffers of `out`.
class ItemSource {
 public:
  virtual ~ItemSource() = default;
  virtual bool next(Item& out) = 0;
};

}  // namespace sslkit::logcut
