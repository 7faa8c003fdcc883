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

KickEvent KickDetector::make_event(const Camera& c, const Sample& now, std::uint32_t cam) const {
  const Candidate& k = c.cand;
  KickEvent e;
  e.t_detect = now.t;
  e.team = k.team;
  e.robot_id = k.id;
  e.camera = cam;
  // Post-kick line through the candidate's second sample and `now`.
  const Sample& a = k.after;
  Vec2 v = now.t > a.t + 1e-4 ? Vec2((now.pos - a.pos) / (now.t - a.t))
                              : Vec2((a.pos - k.before.pos) / std::max(a.t - k.before.t, 1e-4));
  const double speed = v.norm();
  const Vec2 dir = speed > 1e-6 ? Vec2(v / speed) : unit(k.robot_heading);
  // Intersect the line with the kicker's front: the ball left the robot there.
  Vec2 kick_pos = k.before.pos;
  if (k.has_heading) {
    const Vec2 h = unit(k.robot_heading);
    const Vec2 front = k.robot_pos + p_.front_offset * h;
    const double dh = dir.dot(h);
    if (dh > 0.3) {
      const double s = (a.pos - front).dot(h) / dh;  // distance back from `a` along the line
      if (s >= 0 && s < 0.3) kick_pos = a.pos - s * dir;
    }
  }
  double t_kick = a.t;
  if (speed > 1e-3) t_kick = a.t - (a.pos - kick_pos).norm() / speed;
  // The kick happened between the last sample at the robot and the first one away.
  t_kick = std::clamp(t_kick, k.before.t, a.t);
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
      const double ang = std::abs(wrap_angle(angle_of(vr) - angle_of(vk)));
      const Vec2 rp = k.robot_pos + k.robot_vel * (now.t - k.before.t);
      const bool away = (now.pos - rp).norm() > (k.after.pos - rp).norm();
      if (vr.norm() > p_.confirm_speed && v.norm() < p_.max_speed && ang < p_.max_angle && away) {
        if (now.t - last_kick_ >= p_.min_interval) {
          result = make_event(c, now, cam_id);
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
        const Vec2 out = now.pos - rp;
        const double sp = vr.norm();
        const bool radial = out.norm() > 1e-6 && vr.dot(out.normalized()) > p_.min_radial * sp;
        if (sp > p_.fire_speed && v.norm() < p_.max_speed && radial) {
          ++s_.candidates;
          Candidate& k = c.cand;
          k.active = true;
          k.team = r.team;
          k.id = r.id;
          k.robot_pos = rp;
          k.robot_vel = r.state.vel;
          k.robot_heading = r.state.orientation + r.state.omega * (prev.t - r.state.t);
          k.has_heading = r.state.has_orientation;
          k.before = prev;
          k.after = now;
          if (sp > p_.instant_speed) {
            result = make_event(c, now, cam_id);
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
