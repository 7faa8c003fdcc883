#include "vision/kick_detector.hpp"

#include <algorithm>
#include <cmath>

namespace sslkit::vision {

KickDetector::Camera& KickDetector::camera(std::uint32_t id) {
  for (auto& c : cams_)
    if (c.id == id) return c;
  cams_.push_back({});
  cams_.back().id = id;
  return cams_.back();
}

void KickDetector::reset() {
  for (auto& c : cams_) c.n = 0, c.cand.active = false;
}

bool KickDetector::deviates(const Camera& c, const Sample& before, const Sample& now) {
  if (p_.min_deviation <= 0) return true;
  // Least-squares line through the detections up to `before`.
  double st = 0, stt = 0;
  Vec2 sp = Vec2::Zero(), stp = Vec2::Zero();
  int m = 0;
  for (int i = 0; i < c.n; ++i) {
    const Sample& q = c.hist[i];
    if (q.t > before.t + 1e-9 || q.t < before.t - p_.pre_window) continue;
    const double x = q.t - before.t;
    st += x, stt += x * x, sp += q.pos, stp += x * q.pos, ++m;
  }
  if (m < p_.pre_samples) return true;  // too little history: the other validators decide
  const double den = m * stt - st * st;
  const Vec2 v = den > 1e-12 ? Vec2((m * stp - st * sp) / den) : Vec2::Zero();
  const Vec2 p0 = (sp - v * st) / m;  // fitted position at before.t
  if ((now.pos - (p0 + v * (now.t - before.t))).norm() > p_.min_deviation) return true;
  ++s_.no_deviation;
  return false;
}

KickEvent KickDetector::make_event(const Camera& c, const Sample& prev, const Sample& now, std::uint32_t cam,
                                   bool pair_has_kick) const {
  const Candidate& k = c.cand;
  KickEvent e;
  e.t_detect = now.t;
  e.team = k.team;
  e.robot_id = k.id;
  e.camera = cam;
  Vec2 v = (now.pos - prev.pos) / std::max(now.t - prev.t, 1e-4);
  double speed = v.norm();
  // Direction over the longest baseline (from the resting ball): less noise.
  const Vec2 base = now.pos - k.before.pos;
  const Vec2 dir = base.norm() > 1e-6 ? Vec2(base.normalized()) : speed > 1e-6 ? Vec2(v / speed) : unit(k.robot_heading);
  v = speed * dir;
  // Kick position: the last resting detection projected onto the post-kick line;
  // the intersection with the kicker's front line refines it when they agree.
  Vec2 kick_pos = now.pos - (now.pos - k.before.pos).dot(dir) * dir;
  if (k.has_heading) {
    const Vec2 h = unit(k.robot_heading);
    const Vec2 front = k.robot_pos + p_.front_offset * h;
    const double dh = dir.dot(h);
    if (dh > 0.3) {
      const Vec2 f = now.pos - ((now.pos - front).dot(h) / dh) * dir;
      if ((f - kick_pos).norm() < p_.front_agree) kick_pos = f;
    }
  }
  double t_kick;
  if (!pair_has_kick && speed > 1e-3) {
    // If the pair before `prev` should have moved (kick earlier than prev) but
    // did not, the newest pair itself spans the kick.
    const double tk = now.t - (now.pos - kick_pos).norm() / speed;
    const double expect = speed * (prev.t - tk);
    const double moved = (prev.pos - k.before.pos).dot(dir);
    if (tk < prev.t - 1e-4 && moved < 0.5 * expect) pair_has_kick = true;
  }
  if (pair_has_kick) {
    // The pair spans the kick: the time is only known to lie inside it; the
    // model fit refines it (ball_fusion).
    t_kick = 0.5 * (prev.t + now.t);
    speed = (now.pos - kick_pos).norm() / std::max(now.t - t_kick, 1e-4);
    v = speed * dir;
  } else {
    t_kick = speed > 1e-3 ? now.t - (now.pos - kick_pos).norm() / speed : prev.t;
  }
  // The kick happened after the last sample at the robot, at most a few frames back.
  t_kick = std::clamp(t_kick, now.t - p_.max_backtrack, now.t);
  e.t_kick = t_kick;
  e.pos = kick_pos;
  e.vel = v;
  return e;
}

std::optional<KickEvent> KickDetector::observe(std::uint32_t cam_id, double t, const Vec2& pos,
                                               const std::vector<FusedRobot>& robots) {
  Camera& c = camera(cam_id);
  if (c.n > 0 && (t <= c.hist[c.n - 1].t || t - c.hist[c.n - 1].t > p_.max_gap)) {
    if (t <= c.hist[c.n - 1].t) return std::nullopt;  // out of order or duplicate
    c.n = 0;                                            // gap: pairs no longer mean anything
    c.cand.active = false;
  }
  const Sample now{t, pos};
  std::optional<KickEvent> result;
  if (c.n > 0) {
    const Sample& prev = c.hist[c.n - 1];
    const double dt = now.t - prev.t;
    const Vec2 v = (now.pos - prev.pos) / dt;
    if (c.cand.active) {
      // Confirmation by the next pair.
      Candidate& k = c.cand;
      const Vec2 vr = v - k.robot_vel;
      const Vec2 vk = (k.after.pos - k.before.pos) / std::max(k.after.t - k.before.t, 1e-4) - k.robot_vel;
      // Direction consistency. The candidate pair often spans the kick (partly a
      // resting ball, partly a moving one), and subtracting a moving kicker's
      // velocity from it gives a poor direction; the displacement relative to the
      // kicker from the resting sample to now is the long, reliable baseline.
      const double ang_pair = std::abs(wrap_angle(angle_of(vr) - angle_of(vk)));
      const Vec2 rpb = k.robot_pos + k.robot_vel * (k.before.t - k.robot_t);
      const Vec2 base = (now.pos - k.robot_pos - k.robot_vel * (now.t - k.robot_t)) - (k.before.pos - rpb);
      const double ang_base =
          base.norm() > p_.min_travel ? std::abs(wrap_angle(angle_of(vr) - angle_of(base))) : ang_pair;
      const double ang = std::min(ang_pair, ang_base);
      const Vec2 rp = k.robot_pos + k.robot_vel * (now.t - k.robot_t);
      const Vec2 rpa = k.robot_pos + k.robot_vel * (k.after.t - k.robot_t);
      const bool away = (now.pos - rp).norm() > (k.after.pos - rpa).norm();
      const Vec2 d0 = k.before.pos - (k.robot_pos + k.robot_vel * (k.before.t - k.robot_t));
      const Vec2 kd = vk.norm() > 1e-6 ? Vec2(vk.normalized()) : Vec2::UnitX();
      const double travel = (now.pos - rp).dot(kd) - d0.dot(kd);
      if (vr.norm() > p_.confirm_speed && v.norm() < p_.max_speed && ang < p_.max_angle && away &&
          travel > p_.min_travel && deviates(c, k.before, now)) {
        if (now.t - last_kick_ >= p_.min_interval) {
          result = make_event(c, prev, now, cam_id, false);
          last_kick_ = result->t_kick;
          ++s_.kicks;
        }
      } else {
        ++s_.rejected;
      }
      k.active = false;
    } else if (now.t - last_kick_ >= p_.min_interval) {
      // Candidate: the nearest robot to the previous sample, within contact distance.
      int best = -1;
      double bd = p_.contact_dist;
      for (int i = 0; i < static_cast<int>(robots.size()); ++i) {
        const Vec2 rp = robots[i].state.pos + robots[i].state.vel * (prev.t - robots[i].state.t);
        const double d = (rp - prev.pos).norm();
        if (d < bd) bd = d, best = i;
      }
      if (best >= 0) {
        const FusedRobot& r = robots[best];
        const Vec2 rp = r.state.pos + r.state.vel * (prev.t - r.state.t);
        const Vec2 vr = v - r.state.vel;
        const Vec2 rpn = rp + r.state.vel * (now.t - prev.t);
        const Vec2 out = now.pos - rpn;
        const double sp = vr.norm();
        const bool radial = out.norm() > 1e-6 && vr.dot(out.normalized()) > p_.min_radial * sp;
        if (sp > p_.fire_speed && v.norm() < p_.max_speed && radial) {
          ++s_.candidates;
          Candidate& k = c.cand;
          k.active = true;
          k.team = r.team;
          k.id = r.id;
          k.robot_pos = rp;
          k.robot_t = prev.t;
          k.robot_vel = r.state.vel;
          k.robot_heading = r.state.orientation + r.state.omega * (prev.t - r.state.t);
          k.has_heading = r.state.has_orientation;
          k.before = prev;
          k.after = now;
          // Two pairs already leaving the robot (the first one partly before the
          // kick) confirm each other: no need to wait for a third detection.
          bool two_pairs = false;
          if (c.n >= 2) {
            const Sample& pp = c.hist[c.n - 2];
            if (prev.t - pp.t <= p_.max_gap) {
              const Vec2 rpp = r.state.pos + r.state.vel * (pp.t - r.state.t);
              const Vec2 va = (prev.pos - pp.pos) / (prev.t - pp.t) - r.state.vel;
              const Vec2 dir = vr / sp;
              const double travel = (now.pos - rpn).dot(dir) - (pp.pos - rpp).dot(dir);
              two_pairs = va.dot(dir) > 0.5 * va.norm() && va.dot(dir) > p_.two_pair_speed && travel > p_.min_travel &&
                          (pp.pos - rpp).norm() < p_.contact_dist;
              if (two_pairs) k.before = pp;
            }
          }
          // Otherwise (or if the ball has not left its motion yet) the next pair confirms.
          if ((sp > p_.instant_speed || two_pairs) && deviates(c, k.before, now)) {
            result = make_event(c, prev, now, cam_id, !two_pairs);
            last_kick_ = result->t_kick;
            ++s_.kicks;
            k.active = false;
          }
        }
      }
    }
  }
  // Push into the short history.
  if (c.n == static_cast<int>(c.hist.size())) {
    std::rotate(c.hist.begin(), c.hist.begin() + 1, c.hist.end());
    --c.n;
  }
  c.hist[c.n++] = now;
  if (result) {
    // Other cameras' candidates for this kick are obsolete.
    for (auto& o : cams_) o.cand.active = false;
  }
  return result;
}

}  // namespace sslkit::vision
