#pragma once
// The filter/segment engine of `ssl-logcut cut`: a streaming state machine over
// items in time order. Memory is bounded: only the --before look-behind is held,
// and at most `lookbehind_cap_bytes` of it.
//
// What is kept: an item is written when (a) it lies in [--from, --to], (b) the
// referee stage is one of --stage, (c) --team plays, (d) it lies in a command
// window, and (e) it passes --type and --camera. (a)-(d) decide the segments:
// a segment is a maximal run of consecutive items satisfying them; (e) only drops
// items inside a segment. Each segment starts with the latest geometry packet
// seen before it (per vision type), unless that packet is already in the output.
//
// Command windows (--command): anchored at each new referee command matching the
// list, from `before` ahead of it to an end anchor plus `after`:
//   --until CMDS given:  the end anchor is the next command in CMDS;
//   else --after given:  the end anchor is the triggering command itself;
//   else:                the end anchor is the next command that is not a trigger.
// Overlapping windows merge into one segment.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "logcut/item.hpp"
#include "logcut/names.hpp"
#include "logcut/referee_state.hpp"
#include "logcut/time_spec.hpp"

namespace sslkit::logcut {

struct CutOptions {
  std::optional<TimeSpec> from, to;         // --from / --to
  std::vector<CommandPattern> commands;     // --command (empty: no command windows)
  std::int64_t before_ns = 0;               // --before [ns]
  std::optional<std::int64_t> after_ns;     // --after [ns]
  std::vector<CommandPattern> until;        // --until
  std::vector<int> stages;                  // --stage (empty: any)
  std::vector<int> kinds;                   // --type (empty: any)
  std::vector<std::uint32_t> cameras;       // --camera (empty: any)
  std::string team;                         // --team (empty: none)
  bool split = false;                       // --split: each segment is its own output
  // Bound on the --before look-behind buffer (bytes held, payload buffers
  // included); older items are
  // dropped from it with a warning. Keeps peak memory flat on any input.
  std::size_t lookbehind_cap_bytes = 16u << 20;
  // Items later than --to by this much end the reading (logs are in receive order,
  // give or take a little jitter between recorder threads).
  std::int64_t past_to_slack_ns = 1'000'000'000;
};

// Where segments go (one file, or one file per segment with --split).
class SegmentSink {
 public:
  virtual ~SegmentSink() = default;
  virtual void begin_segment(int number) = 0;  // 1, 2, ...
  virtual void write(const Item& item) = 0;
  virtual void end_segment() = 0;
};

struct CutStats {
  std::uint64_t items_in = 0;
  std::uint64_t items_out = 0;      // including geometry packets inserted at segment starts
  std::uint64_t geometry_inserted = 0;
  std::uint64_t index_dropped = 0;  // index records of inputs (never copied)
  int segments = 0;
  bool lookbehind_truncated = false;
  bool team_seen = false;           // --team appeared in a referee message
};

class Cutter {
 public:
  Cutter(CutOptions opts, SegmentSink& sink);
  // Feed items in time order. A borrowed payload need only stay valid during the
  // call: what the cutter holds on to (look-behind, geometry) it copies.
  void push(const Item& item);
  // End of input: closes the open segment.
  void finish();
  // True once the input is past --to: the caller may stop reading.
  bool done() const { return done_; }
  // With --from: the earliest time worth reading from, once the log start is known
  // (for seeking with an index). Items before it can still affect the state.
  std::optional<std::int64_t> seek_time(std::int64_t log_start_ns) const;
  const CutStats& stats() const { return stats_; }

  // For a reader that starts in the middle of a log (seeking with an index): the
  // log's real start (for relative times; the earliest of this and the first item
  // wins) and the last referee message before the first item read (state only: it
  // is not written and triggers nothing).
  void set_log_start(std::int64_t t_ns);
  void prime_referee(const std::string& payload);

  // Whether `type` is written at all (--type), for callers that skip early.
  bool kind_selected(int type) const;

 private:
  struct Buffered {
    Item item;
    bool flag;  // conditions (a)-(c) at its arrival
  };
  struct GeometrySlot {
    Item item;
    std::uint64_t seq = 0;  // 0: none yet
  };

  bool flag_now(std::int64_t t) const;
  bool covered(std::int64_t t) const;
  void on_command(std::int64_t t, int command);
  void decide(const Item& item, bool active);       // inline: the common case
  void decide_full(const Item& item, bool active);  // everything else
  void store_geometry(GeometrySlot& slot, const Item& item);
  void emit(const Item& item);
  void evict_front();
  static std::size_t footprint(const Buffered& b);
  void recycle(Buffered& b);
  static constexpr std::size_t kMaxSpares = 2048;
  GeometrySlot* geometry_slot(const Item& item);  // null unless a geometry packet
  bool passes_record_filters(const Item& item) const;

  CutOptions o_;
  SegmentSink& sink_;
  CutStats stats_;
  RefereeState ref_;
  bool started_ = false;
  std::optional<std::int64_t> log_start_hint_;
  std::int64_t from_ns_ = INT64_MIN, to_ns_ = INT64_MAX;
  bool done_ = false;
  bool in_segment_ = false;
  bool cmd_mode_ = false;
  // Referee messages are followed only when a filter depends on them (a plain time
  // cut skips the wire scan).
  bool needs_referee_ = false;
  // The current command window.
  bool has_window_ = false;
  std::int64_t w_start_ = 0, w_end_ = 0;
  bool pending_ = false;  // end anchor not seen yet
  // Look-behind (only in command mode with before > 0), and recycled items.
  std::deque<Buffered> buffer_;
  std::size_t buffer_bytes_ = 0;
  std::vector<Buffered> spare_;
  // Latest geometry per vision type (0: legacy type 2, 1: type 4), and which of
  // them the current output already holds.
  GeometrySlot geom_[2];
  std::uint64_t geom_seq_ = 0;
  std::uint64_t written_geom_[2] = {0, 0};
};

}  // namespace sslkit::logcut
