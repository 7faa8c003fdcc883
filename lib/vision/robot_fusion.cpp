#include "vision/robot_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sslkit::vision {

bool RobotFusion::merge(const Entry& e, double t, RobotEstimate* out) const {
  // Predictions of every fresh tracker; the most certain one anchors the merge.
  const RobotEstimate* best = nullptr;
  RobotEstimate preds[16];
  int n = 0;
  double newest = -1e300;
  for (const auto& c : e.cams) newest = std::max(newest, c.tracker.last_update());
  for (const auto& c : e.cams) {
    if (n == 16) break;
    const double lu = c.tracker.last_update();
    if (lu < newest - p_.merge_stale) continue;
    // An unseen robot is extrapolated only so far: beyond that, hold.
    const double tp = std::min(t, lu + p_.max_extrapolation);
    preds[n] = c.tracker.predict(std::max(tp, lu));
    if (!best || preds[n].pos_var < best->pos_var) best = &preds[n];
    ++n;
  }
  if (!best) return false;
  double w_sum = 0, wo_sum = 0;
  Vec2 pos = Vec2::Zero(), vel = Vec2::Zero();
  double th = 0, om = 0;
  bool has_th = false;
  const double th0 = best->orientation;
  for (int i = 0; i < n; ++i) {
    const RobotEstimate& r = preds[i];
    if ((r.pos - best->pos).norm() > p_.merge_outlier) continue;
    const double w = 1.0 / std::max(r.pos_var, 1e-12);
    pos += w * r.pos;
    vel += w * r.vel;
    w_sum += w;
    if (r.has_orientation) {
      const double wo = 1.0 / std::max(r.orient_var, 1e-12);
      // Orientation as an offset from the anchor: immune to the 2*pi ambiguity.
      th += wo * wrap_angle(r.orientation - th0);
      om += wo * r.omega;
      wo_sum += wo;
      has_th = true;
    }
  }
  *out = *best;
  out->t = t;
  out->pos = pos / w_sum;
  out->vel = vel / w_sum;
  out->pos_var = 1.0 / w_sum;
  if (has_th) {
    out->orientation = wrap_angle(th0 + th / wo_sum);
    out->omega = om / wo_sum;
    out->orient_var = 1.0 / wo_sum;
    out->has_orientation = true;
  } else {
    out->orientation = 0;
    out->omega = 0;
    out->has_orientation = false;
  }
  return out->pos.allFinite() && out->vel.allFinite() && std::isfinite(out->orientation) &&
         std::isfinite(out->omega);
}

void RobotFusion::note_accept(Entry& e, double t) {
  ++s_.accepted;
  if (!e.active) {
    e.active = true;
    e.first_seen = t;
    e.streak = 0;
  }
  if (t - e.last_seen > p_.publish_gap) e.streak = 0;
  ++e.streak;
  e.last_seen = std::max(e.last_seen, t);
}

void RobotFusion::apply(std::uint32_t sl, std::uint32_t camera, double t, const RobotDetection& d) {
  Entry& e = e_[sl];
  // Unseen this long, the robot is gone (what fuse() does at an output tick, here by
  // frame time: without output ticks in a gap the old tracks would take a robot
  // placed elsewhere as a fast move and fly off with that velocity).
  if (e.active && t - e.last_seen > p_.unpublish_after) e = Entry{};
  CamTracker* ct = nullptr;
  for (auto& c : e.cams)
    if (c.camera == camera) ct = &c;
  if (ct && t - ct->tracker.last_update() > p_.tracker_timeout) {
    // This camera lost the robot for a while (it was in a neighbour's view): its own
    // old state is stale, so it starts again like a hand-over.
    e.cams.erase(e.cams.begin() + (ct - e.cams.data()));
    ct = nullptr;
  }
  if (!ct) {
    if (e.cams.size() >= 16) return;  // bounded: more cameras than any field has
    RobotEstimate fused;
    if (e.active && merge(e, t, &fused) && (fused.pos - d.pos).norm() < p_.handover_radius) {
      // Hand-over: continue the fused motion, then let this detection correct it.
      e.cams.push_back({camera, RobotTracker(p_.tracker, fused)});
      ++s_.handovers;
      ct = &e.cams.back();
    } else {
      e.cams.push_back({camera, RobotTracker(p_.tracker, t, d.pos, d.orientation)});
      note_accept(e, t);
      return;
    }
  }
  switch (ct->tracker.update(t, d.pos, d.orientation)) {
    case RobotUpdate::kAccepted:
      note_accept(e, t);
      break;
    case RobotUpdate::kReset:
      ++s_.resets;
      note_accept(e, t);
      break;
    case RobotUpdate::kRejectedPosition:
      ++s_.rejected_position;
      break;
    case RobotUpdate::kRejectedOrientation:
      ++s_.rejected_orientation;
      break;
    case RobotUpdate::kStale:
      ++s_.stale;
      break;
  }
}

void RobotFusion::process(const CameraFrame& f) {
  const double t = f.t;
  const double ghost_r = p_.ghost_radius_factor * p_.robot_radius;
  // Predicted positions of published robots, for the ghost test.
  std::vector<FusedRobot>& pub = pub_;
  published_at(t, &pub);
  const std::size_t n = f.robots.size();
  scratch_.assign(n, 1);  // 1 = still a candidate
  s_.detections += n;
  for (std::size_t i = 0; i < n; ++i) {
    if (!scratch_[i]) continue;
    const RobotDetection& d = f.robots[i];
    const std::uint32_t sl = slot(d.team, d.id);
    // Where this id is expected: the fused state if any, else this detection.
    Vec2 expect = d.pos;
    bool tracked = false;
    for (const auto& r : pub)
      if (r.team == d.team && r.id == d.id) expect = r.state.pos, tracked = true;
    // Duplicate ids in one frame: keep the detection nearest the track.
    std::size_t pick = i;
    for (std::size_t j = i + 1; j < n; ++j) {
      const RobotDetection& o = f.robots[j];
      if (!scratch_[j] || o.team != d.team || o.id != d.id) continue;
      ++s_.duplicates;
      if ((o.pos - expect).norm() < (f.robots[pick].pos - expect).norm()) {
        scratch_[pick] = 0;
        pick = j;
      } else {
        scratch_[j] = 0;
      }
    }
    scratch_[pick] = 0;
    const RobotDetection& dd = f.robots[pick];
    // Ghost: sits on another published robot, and is not where this id is tracked.
    bool ghost = false;
    for (const auto& r : pub) {
      if (r.team == dd.team && r.id == dd.id) continue;
      if ((r.state.pos - dd.pos).norm() < ghost_r && (!tracked || (expect - dd.pos).norm() > ghost_r)) {
        ghost = true;
        break;
      }
    }
    if (ghost) {
      ++s_.ghosts;
      continue;
    }
    apply(sl, f.camera, t, dd);
  }
}

void RobotFusion::published_at(double t, std::vector<FusedRobot>* out) const {
  out->clear();
  for (std::uint32_t sl = 0; sl < kSlots; ++sl) {
    const Entry& e = e_[sl];
    if (!e.published) continue;
    FusedRobot r;
    if (!merge(e, t, &r.state)) continue;
    r.team = sl > kMaxRobotId ? TeamColor::kBlue : TeamColor::kYellow;
    r.id = sl % (kMaxRobotId + 1);
    r.last_seen = e.last_seen;
    r.published = true;
    out->push_back(r);
  }
}

const std::vector<FusedRobot>& RobotFusion::fuse(double t) {
  out_.clear();
  for (std::uint32_t sl = 0; sl < kSlots; ++sl) {
    Entry& e = e_[sl];
    if (!e.active) continue;
    // Forget trackers of cameras that no longer see the robot.
    e.cams.erase(std::remove_if(e.cams.begin(), e.cams.end(),
                                [&](const CamTracker& c) {
                                  return t - c.tracker.last_update() > p_.tracker_lifetime;
                                }),
                 e.cams.end());
    if (e.cams.empty() || t - e.last_seen > p_.unpublish_after) {
      e = Entry{};
      continue;
    }
    if (!e.published && e.streak >= p_.publish_updates && t - e.last_seen <= p_.publish_gap)
      e.published = true;
    FusedRobot r;
    if (!merge(e, t, &r.state)) continue;
    r.team = sl > kMaxRobotId ? TeamColor::kBlue : TeamColor::kYellow;
    r.id = sl % (kMaxRobotId + 1);
    r.last_seen = e.last_seen;
    r.published = e.published;
    const double unseen = std::max(0.0, t - e.last_seen);
    r.visibility = std::clamp(1.0 - unseen / p_.visibility_horizon, 0.0, 1.0);
    out_.push_back(r);
  }
  return out_;
}

}  // namespace sslkit::vision
