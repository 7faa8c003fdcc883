#include "logcut/cutter.hpp"

#include <algorithm>

#include "core/diag.hpp"
#include "logcut/wire.hpp"

namespace sslkit::logcut {
namespace {
constexpr std::int64_t kForever = INT64_MAX;
}  // namespace

Cutter::Cutter(CutOptions opts, SegmentSink& sink) : o_(std::move(opts)), sink_(sink) {
  cmd_mode_ = !o_.commands.empty();
  needs_referee_ = cmd_mode_ || !o_.stages.empty() || !o_.team.empty();
}

bool Cutter::kind_selected(int type) const {
  return o_.kinds.empty() || std::find(o_.kinds.begin(), o_.kinds.end(), type) != o_.kinds.end();
}

std::optional<std::int64_t> Cutter::seek_time(std::int64_t log_start_ns) const {
  if (!o_.from) return std::nullopt;
  std::int64_t t = o_.from->resolve(log_start_ns);
  if (cmd_mode_) t -= o_.before_ns;
  return t;
}

inline bool Cutter::flag_now(std::int64_t t) const {
  if (t < from_ns_ || t > to_ns_) return false;
  if (!o_.stages.empty() &&
      (!ref_.valid() || std::find(o_.stages.begin(), o_.stages.end(), ref_.stage()) == o_.stages.end()))
    return false;
  if (!o_.team.empty() && ref_.colour_of(o_.team) == Colour::kNone) return false;
  return true;
}

// Most items of a cut are neither written nor end a segment: they only update the
// latest geometry. That case stays inline (a raw cut pushes ~1.5 M items per GB).
inline void Cutter::decide(const Item& item, bool active) {
  if (active || in_segment_) return decide_full(item, active);
  const int type = item.rec.type;
  if ((type == kVisionType || type == kLegacyType) && vision_has_geometry(item.payload()))
    store_geometry(geom_[type == kVisionType ? 1 : 0], item);
}

bool Cutter::covered(std::int64_t t) const {
  return has_window_ && t >= w_start_ && (pending_ || t <= w_end_);
}

void Cutter::on_command(std::int64_t t, int command) {
  const bool team_given = !o_.team.empty();
  const Colour team = team_given ? ref_.colour_of(o_.team) : Colour::kNone;
  const bool trigger = matches_any(o_.commands, command, team, team_given);
  const bool after_given = o_.after_ns.has_value();
  const std::int64_t after = after_given ? *o_.after_ns : 0;
  // An end anchor for a window still waiting for one.
  if (has_window_ && pending_ && !trigger) {
    bool end = !o_.until.empty() ? matches_any(o_.until, command, team, team_given) : !after_given;
    if (end) {
      pending_ = false;
      w_end_ = t + after;
    }
  }
  if (!trigger) return;
  const std::int64_t start = t - o_.before_ns;
  const bool open = has_window_ && (pending_ || w_end_ >= start);
  if (!open) w_start_ = start;
  has_window_ = true;
  if (!o_.until.empty() || !after_given) {
    pending_ = true;
  } else {
    w_end_ = open && !pending_ ? std::max(w_end_, t + after) : t + after;
  }
  // Release the look-behind the window now covers, in order.
  while (!buffer_.empty()) {
    Buffered& b = buffer_.front();
    decide(b.item, b.flag && covered(b.item.rec.t_ns));
    recycle(b);
    buffer_.pop_front();
  }
}

// Memory an entry holds: what the cap counts, so it bounds the real footprint.
std::size_t Cutter::footprint(const Buffered& b) { return sizeof(Buffered) + b.item.rec.payload.capacity(); }

void Cutter::recycle(Buffered& b) {
  buffer_bytes_ -= footprint(b);
  // A few spares keep the steady state free of allocations; more would only hold memory.
  if (spare_.size() < kMaxSpares) spare_.push_back(std::move(b));
}

void Cutter::evict_front() {
  Buffered& b = buffer_.front();
  decide(b.item, false);
  recycle(b);
  buffer_.pop_front();
}

void Cutter::push(const Item& item) {
  const int type = item.rec.type;
  if (type == kIndexType) {
    ++stats_.index_dropped;
    return;
  }
  ++stats_.items_in;
  const std::int64_t t = item.rec.t_ns;
  if (!started_) {
    started_ = true;
    const std::int64_t start = log_start_hint_ ? std::min(*log_start_hint_, t) : t;
    if (o_.from) from_ns_ = o_.from->resolve(start);
    if (o_.to) to_ns_ = o_.to->resolve(start);
  }
  if (type == kRefereeType && needs_referee_) {
    RefereeUpdate u = ref_.update(item.payload());
    if (u.parsed && !o_.team.empty() && ref_.colour_of(o_.team) != Colour::kNone) stats_.team_seen = true;
    if (u.parsed && u.new_command && cmd_mode_) on_command(t, ref_.command());
  }
  const bool flag = flag_now(t);
  if (!cmd_mode_) {
    decide(item, flag);
  } else if (covered(t)) {
    decide(item, flag);
  } else if (o_.before_ns > 0) {
    // Might be claimed by a trigger within `before`: hold it back.
    while (!buffer_.empty() && buffer_.front().item.rec.t_ns < t - o_.before_ns) evict_front();
    Buffered b;
    if (!spare_.empty()) {
      b = std::move(spare_.back());
      spare_.pop_back();
    }
    b.item = item;  // a copy: the reader's buffer moves on
    b.flag = flag;
    buffer_bytes_ += footprint(b);
    buffer_.push_back(std::move(b));
    while (buffer_bytes_ > o_.lookbehind_cap_bytes && !buffer_.empty()) {
      if (!stats_.lookbehind_truncated)
        warn("--before look-behind exceeds its memory cap of " +
             std::to_string(o_.lookbehind_cap_bytes >> 20) + " MiB; older messages are dropped from it");
      stats_.lookbehind_truncated = true;
      evict_front();
    }
  } else {
    decide(item, false);
  }
  if (o_.to && t > to_ns_ && t - to_ns_ > o_.past_to_slack_ns) done_ = true;
}

void Cutter::set_log_start(std::int64_t t_ns) { log_start_hint_ = t_ns; }

void Cutter::prime_referee(const std::string& payload) { ref_.update(payload); }

void Cutter::finish() {
  while (!buffer_.empty()) evict_front();
  if (in_segment_) {
    in_segment_ = false;
    sink_.end_segment();
  }
  spare_.clear();
}

Cutter::GeometrySlot* Cutter::geometry_slot(const Item& item) {
  const int type = item.rec.type;
  if (type != kVisionType && type != kLegacyType) return nullptr;
  if (!vision_has_geometry(item.payload())) return nullptr;
  return &geom_[type == kVisionType ? 1 : 0];
}

bool Cutter::passes_record_filters(const Item& item) const {
  const int type = item.rec.type;
  if (!kind_selected(type)) return false;
  if (!o_.cameras.empty() && (type == kVisionType || type == kLegacyType)) {
    VisionScan s = scan_vision(item.payload());
    if (s.ok && s.has_geometry) return true;  // geometry always passes
    if (!s.ok || !s.has_detection) return false;
    return std::find(o_.cameras.begin(), o_.cameras.end(), s.camera_id) != o_.cameras.end();
  }
  return true;
}

void Cutter::emit(const Item& item) {
  sink_.write(item);
  ++stats_.items_out;
}

void Cutter::decide_full(const Item& item, bool active) {
  GeometrySlot* slot = geometry_slot(item);
  if (active) {
    if (!in_segment_) {
      in_segment_ = true;
      ++stats_.segments;
      if (o_.split) written_geom_[0] = written_geom_[1] = 0;
      sink_.begin_segment(stats_.segments);
      // Make the segment self-contained: the latest geometry before it.
      for (int i = 0; i < 2; ++i) {
        GeometrySlot& g = geom_[i];
        if (g.seq == 0 || g.seq == written_geom_[i] || slot == &g) continue;
        if (!kind_selected(g.item.rec.type)) continue;
        emit(g.item);
        ++stats_.geometry_inserted;
        written_geom_[i] = g.seq;
      }
    }
    if (passes_record_filters(item)) {
      emit(item);
      if (slot) written_geom_[slot - geom_] = geom_seq_ + 1;
    }
  } else if (in_segment_) {
    in_segment_ = false;
    sink_.end_segment();
  }
  if (slot) store_geometry(*slot, item);
}

void Cutter::store_geometry(GeometrySlot& slot, const Item& item) {
  slot.seq = ++geom_seq_;
  slot.item = item;  // a copy (reuses the slot's storage)
}

}  // namespace sslkit::logcut
