#pragma once
// Template part of ball_tracker.hpp (association with a caller-given deceleration).
#include <algorithm>
#include <cmath>
#include <limits>

namespace sslkit::vision {

template <class Decel, class MaxDv>
void CameraBallTracker::process(double t, const std::vector<BallDetection>& balls, std::uint64_t* next_uid,
                                Decel&& decel, MaxDv&& max_dv, std::vector<BallAssociation>* out) {
  const BallTrackerParams& p = *p_;
  const int nd = static_cast<int>(balls.size());
  s_.detections += static_cast<std::uint64_t>(nd);
  // Clutter: count neighbours (quadratic, but a frame has a handful of balls).
  keep_.assign(static_cast<std::size_t>(nd), 1);
  if (nd > p.clutter_count) {
    const double r2 = p.clutter_radius * p.clutter_radius;
    for (int i = 0; i < nd; ++i) {
      int near = 0;
      for (int j = 0; j < nd; ++j)
        if (i != j && (balls[i].pos - balls[j].pos).squaredNorm() < r2) ++near;
      if (near > p.clutter_count) keep_[i] = 0, ++s_.clutter;
    }
  }
  // Greedy global nearest-neighbour: all gated pairs, shortest first.
  pairs_.clear();
  const int nh = static_cast<int>(h_.size());
  for (int k = 0; k < nh; ++k) {
    const BallHypothesis& h = h_[k];
    const double dt = std::max(0.0, t - h.t);
    const Vec2 acc = decel(h.uid, h.vel(), dt);
    const Vec2 pred = h.pos_at(t) + 0.5 * acc * dt * dt;
    // The ball can have moved off its prediction only as far as its possible
    // velocity change allows (plus the noise of prediction and detection).
    const double dv = max_dv(h, dt);
    const double gate_dv = std::isfinite(dv) ? dv * dt + p.innovation_kick * std::sqrt(h.pos_var_at(t, p.sigma_acc) +
                                                                               p.sigma_pos * p.sigma_pos)
                                     : std::numeric_limits<double>::infinity();
    const double gate = std::clamp(std::min(p.gate_speed * dt, gate_dv), p.gate_min, p.gate_max);
    // The state before the last jump, predicted the same way.
    Vec2 bpred = pred;
    double bgate = -1;
    if (h.before) {
      const BallHypothesis::Before& b = *h.before;
      const double bdt = std::max(0.0, t - b.t);
      const Vec2 bvel(b.x.vel(), b.y.vel());
      const Vec2 bacc = decel(h.uid, bvel, bdt);
      bpred = Vec2(b.x.pos_ahead(bdt), b.y.pos_ahead(bdt)) + 0.5 * bacc * bdt * bdt;
      bgate = std::clamp(p.gate_speed * bdt, p.gate_min, p.gate_max);
    }
    for (int i = 0; i < nd; ++i) {
      if (!keep_[i]) continue;
      const double d = (balls[i].pos - pred).norm();
      const double db = bgate >= 0 ? (balls[i].pos - bpred).norm() : std::numeric_limits<double>::infinity();
      if (db < d && db <= bgate) pairs_.push_back({db, i, k, true});
      else if (d <= gate) pairs_.push_back({d, i, k, false});
    }
  }
  std::sort(pairs_.begin(), pairs_.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  det_used_.assign(static_cast<std::size_t>(nd), 0);
  hyp_used_.assign(static_cast<std::size_t>(nh), 0);
  for (const Pair& pr : pairs_) {
    if (det_used_[pr.det] || hyp_used_[pr.hyp]) continue;
    det_used_[pr.det] = hyp_used_[pr.hyp] = 1;
    BallHypothesis& h = h_[pr.hyp];
    double t_retracted = -1;
    if (pr.before) {
      // The detection follows the old state: the jump was a false blob; take it back.
      t_retracted = h.t;
      h.x = h.before->x;
      h.y = h.before->y;
      h.t = h.before->t;
      h.updates = h.before->updates;
      h.last_raw = h.before->last_raw;
      ++s_.retracted;
    }
    h.before.reset();
    const double dt = std::max(0.0, t - h.t);
    const Vec2 acc = decel(h.uid, h.vel(), dt);
    const Vec2 z = balls[pr.det].pos;
    // A large innovation (a kick, a bounce off a robot) opens the filter for this step.
    const Vec2 pred = h.pos_at(t) + 0.5 * acc * dt * dt;
    const double sig = std::sqrt(h.pos_var_at(t, p.sigma_acc) + p.sigma_pos * p.sigma_pos);
    h.maneuver = (z - pred).norm() > p.innovation_kick * sig && (z - pred).norm() > 3 * p.sigma_pos;
    if (h.maneuver && h.updates >= static_cast<std::uint32_t>(p.mature_updates))
      h.before = BallHypothesis::Before{h.x, h.y, h.t, h.updates, h.last_raw};
    const double sa = h.maneuver ? p.sigma_acc_kick : p.sigma_acc;
    h.x.predict(dt, sa, acc.x());
    h.y.predict(dt, sa, acc.y());
    h.x.update(z.x(), p.sigma_pos);
    h.y.update(z.y(), p.sigma_pos);
    if (!h.x.finite() || !h.y.finite()) {  // never carry a NaN forward
      h.x.reset(z.x(), 0, p.sigma_pos, p.init_sigma_vel);
      h.y.reset(z.y(), 0, p.sigma_pos, p.init_sigma_vel);
    }
    h.t = t;
    h.last_raw = z;
    ++h.updates;
    out->push_back({h.uid, camera_, t, z, false, t_retracted});
  }
  for (int i = 0; i < nd; ++i) {
    if (!keep_[i] || det_used_[i]) continue;
    if (static_cast<int>(h_.size()) >= p.max_per_camera) {
      // Evict the track seen longest ago (rarely: the camera is full of blobs).
      auto oldest = std::min_element(h_.begin(), h_.end(),
                                     [](const BallHypothesis& a, const BallHypothesis& b) { return a.t < b.t; });
      h_.erase(oldest);
      ++s_.evicted;
    }
    BallHypothesis h;
    h.uid = (*next_uid)++;
    h.camera = camera_;
    h.x.reset(balls[i].pos.x(), 0, p.sigma_pos, p.init_sigma_vel);
    h.y.reset(balls[i].pos.y(), 0, p.sigma_pos, p.init_sigma_vel);
    h.t = h.t_first = t;
    h.updates = 1;
    h.last_raw = balls[i].pos;
    h_.push_back(h);
    ++s_.new_tracks;
    out->push_back({h.uid, camera_, t, balls[i].pos, true, -1});
  }
}

}  // namespace sslkit::vision
