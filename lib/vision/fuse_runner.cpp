#include "vision/fuse_runner.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "core/signals.hpp"
#include "core/time.hpp"
#include "io/source.hpp"
#include "sslkit.pb.h"

namespace sslkit::vision {
namespace {

class Writer {
 public:
  Writer(const FuseOptions& o, VisionFilter& vf, MessageSink& out, MessageSink* tracked)
      : o_(o), vf_(vf), out_(out), tracked_(tracked), uuid_(make_uuid(o.uuid_seed)) {}

  void emit(double t) {
    const Snapshot& s = vf_.snapshot(t);
    Envelope env;
    env.set_t_ns(s_to_ns(t));
    env.set_source(o_.source_name);
    env.set_seq(seq_++);
    build_world_state(s, vf_.field(), vf_.model(), o_.world, env.mutable_world());
    out_.write(env);
    if (tracked_) {
      Envelope te;
      te.set_t_ns(env.t_ns());
      te.set_source(o_.source_name);
      te.set_seq(env.seq());
      build_tracker_packet(s, uuid_, o_.source_name, te.mutable_tracked());
      tracked_->write(te);
    }
    ++count_;
  }
  // The state time for an output right after data up to `newest`.
  double state_time(double newest) const {
    if (o_.predict_now) {
      if (auto t = vf_.capture_time_of(ns_to_s(now_ns()))) return std::max(*t, newest);
    }
    return newest + o_.predict;
  }
  std::uint64_t count() const { return count_; }

 private:
  const FuseOptions& o_;
  VisionFilter& vf_;
  MessageSink& out_;
  MessageSink* tracked_;
  std::string uuid_;
  std::uint64_t seq_ = 0;
  std::uint64_t count_ = 0;
};

}  // namespace

FuseResult run_fusion(const FuseOptions& o, MessageSource& vision, MessageSource* referee, MessageSink& out,
                      MessageSink* tracked) {
  VisionFilter vf(o.vision);
  Writer w(o, vf, out, tracked);
  FuseResult r;
  std::vector<MessageSource*> srcs{&vision};
  if (referee) srcs.push_back(referee);
  const double period = o.rate > 0 ? 1.0 / o.rate : 0;
  double next_tick = 0;  // capture time of the next fixed-rate output
  Envelope env;

  auto after_frames = [&](int processed) {
    if (processed <= 0 || !vf.has_data()) return;
    const double newest = vf.newest_capture();
    if (period <= 0) {
      w.emit(w.state_time(newest));
      return;
    }
    // Rate-limited: stamped at the newest capture (the state is exact there), as
    // TIGERs does; a gap of many ticks emits one output, not thousands.
    if (next_tick == 0) next_tick = newest;
    if (newest >= next_tick) {
      w.emit(w.state_time(newest));
      next_tick = std::max(next_tick + period, newest - period);
    }
  };

  while (!stop_requested()) {
    const int i = poll_sources(srcs, 100);
    if (i == kAllEnded) break;
    if (i < 0) continue;
    if (srcs[i]->next(env, 0) != MessageSource::Status::kMessage) continue;
    ++r.inputs;
    const double t_recv = env.has_t_ns() ? ns_to_s(env.t_ns()) : 0.0;
    switch (env.payload_case()) {
      case Envelope::kVision:
        after_frames(vf.push(env.vision(), t_recv));
        break;
      case Envelope::kReferee:
        // Passed through unchanged: the next tool needs the game state too.
        out.write(env);
        if (tracked) tracked->flush();
        ++r.passed;
        break;
      default:
        ++r.ignored;
        break;
    }
  }
  after_frames(vf.flush());
  out.flush();
  if (tracked) tracked->flush();
  r.outputs = w.count();
  r.damaged = vision.damaged() || (referee && referee->damaged());
  if (o.stats) std::fputs(describe_stats(vf).c_str(), stderr);
  return r;
}

std::string describe_stats(const VisionFilter& vf) {
  std::ostringstream s;
  const auto& v = vf.stats();
  const auto& b = vf.buffer_stats();
  const auto& rs = vf.robot_stats();
  const auto& bs = vf.ball_stats();
  const auto& ks = vf.kick_stats();
  s << "packets " << v.packets << ", camera frames " << v.frames << ", geometry " << v.geometry
    << ", bad frames " << v.bad_frames << ", missed frames " << v.missed_frames << "\n";
  s << "dropped at the boundary: non-finite balls " << v.conversion.nonfinite_balls << ", robots "
    << v.conversion.nonfinite_robots << ", bad ids " << v.conversion.bad_ids << "\n";
  s << "re-sorting: reordered " << b.reordered << ", late " << b.late << " (dropped " << b.late_dropped
    << "), overflow " << b.overflow << "\n";
  s << "robots: detections " << rs.detections << ", accepted " << rs.accepted << ", rejected position "
    << rs.rejected_position << ", rejected orientation " << rs.rejected_orientation << ", resets " << rs.resets
    << ", ghosts " << rs.ghosts << ", duplicate ids " << rs.duplicates << ", hand-overs " << rs.handovers
    << ", stale " << rs.stale << "\n";
  s << "ball: primary changes " << bs.primary_changes << ", kicks " << bs.kicks << " (chips " << bs.chips
    << ", ended by fit " << bs.kicks_ended_by_fit << "), attached " << bs.attached << ", kick candidates "
    << ks.candidates << ", rejected " << ks.rejected << "\n";
  for (std::uint32_t c = 0; c < CameraPositions::kMaxCameras; ++c)
    if (const CameraClock* k = vf.clock(c)) {
      s << "camera " << c << ": " << k->frames() << " frames, " << k->frame_rate() << " Hz, jitter "
        << k->jitter() * 1e3 << " ms, missed " << k->missed() << ", resets " << k->resets();
      if (k->has_camera_clock()) s << ", camera clock offset " << k->camera_clock_offset() << " s";
      s << "\n";
    }
  return s.str();
}

}  // namespace sslkit::vision
