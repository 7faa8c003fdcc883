#pragma once
// The unit that flows through the cutter, the merger and `info`: one log record,
// and, when it came from a stream envelope, the envelope itself (kept verbatim so
// envelope -> envelope conversion is lossless).
//
// The payload is either borrowed (a view into the reader's buffer: no copy on the
// path from read() to write(), which is what makes a raw cut run near `cat` speed)
// or owned (its own storage, for what is kept beyond the source's next call: the
// --before look-behind, geometry packets, tests).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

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
  // rec.t_ns; rec.type: a log type, or a kind from names.hpp (kKindWorld, ...) for
  // envelope payloads without one; rec.offset: byte offset in its input (for
  // messages); rec.payload: the item's own storage (read the bytes through
  // payload(): a borrowed item leaves rec.payload empty).
  LogRecord rec;
  int input = 0;                        // index of the input it came from
  std::uint64_t seq = 0;                // record number within its input (from 0)
  std::shared_ptr<const Envelope> env;  // set for stream-envelope inputs

  Item() = default;
  // A copy owns its payload (it outlives the source's buffer); a move keeps
  // borrowing what was borrowed.
  Item(const Item& o) : rec(o.rec), input(o.input), seq(o.seq), env(o.env) {
    if (o.borrowed_) rec.payload.assign(o.view_.data(), o.view_.size());
  }
  Item(Item&& o) noexcept = default;
  Item& operator=(const Item& o) {
    if (this != &o) {
      rec.t_ns = o.rec.t_ns;
      rec.type = o.rec.type;
      rec.offset = o.rec.offset;
      input = o.input;
      seq = o.seq;
      env = o.env;
      set_payload(o.payload());  // reuses this item's storage
    }
    return *this;
  }
  Item& operator=(Item&& o) noexcept = default;

  // The message bytes as a log would hold them.
  std::string_view payload() const { return borrowed_ ? view_ : std::string_view(rec.payload); }
  // Borrow bytes that stay valid for as long as the item is used (a reader's buffer).
  void borrow(std::string_view bytes) {
    view_ = bytes;
    borrowed_ = true;
    rec.payload.clear();  // keeps its capacity for a later copy
  }
  // Copy bytes into the item's own storage (its capacity is reused).
  void set_payload(std::string_view bytes) {
    rec.payload.assign(bytes.data(), bytes.size());
    borrowed_ = false;
  }
  // Makes a borrowed item independent of its source's buffer.
  void keep() {
    if (borrowed_) set_payload(view_);
  }
  bool borrowed() const { return borrowed_; }
  // The record with its own copy of the payload.
  LogRecord record() const { return LogRecord{rec.t_ns, rec.type, std::string(payload()), rec.offset}; }

 private:
  std::string_view view_;  // the borrowed bytes (when borrowed_)
  bool borrowed_ = false;
};

// A stream of items in time order. next() reuses the storage of `out`; a
// borrowed payload stays valid until the next call of next() on the same source.
class ItemSource {
 public:
  virtual ~ItemSource() = default;
  virtual bool next(Item& out) = 0;
};

}  // namespace sslkit::logcut
