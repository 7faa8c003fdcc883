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
  for (auto& c : cams_) c.n = 0, c.cand.active = false, c.contact.active = false, c.after_gap = false;
  all_n_ = 0;
}

KickEvent KickDetector::make_event(const Candidate& k, const Sample& prev, const Sample& now, std::uint32_t cam,
                                   bool pair_has_kick) const {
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

void KickDetector::backtrack_before_pair(const Camera& c, const Sample& now, KickEvent* e) const {
  if (p_.pair_moved_min <= 0 || c.n < 2) return;
  const Sample& prev = c.hist[c.n - 1];
  const Sample& older = c.hist[c.n - 2];
  if (prev.t - older.t > p_.max_gap) return;
  Vec2 p0, v;
  if (!pre_fit(c, older, &p0, &v) || v.norm() > p_.max_speed) return;
  const Vec2 u = (now.pos - prev.pos) / (now.t - prev.t);  // the pair's velocity: the ball in flight
  const Vec2 dv = u - v;
  if (dv.norm() < 1e-3) return;
  const Vec2 dir = dv.normalized();
  if ((prev.pos - (p0 + v * (prev.t - older.t))).dot(dir) < p_.pair_moved_min) return;
  // Where the pair's line is closest to the pre-kick track (as the launch cue does).
  const Vec2 d_old = now.pos + u * (older.t - now.t) - p0;
  const double tk = std::clamp(older.t - d_old.dot(dv) / dv.squaredNorm(), older.t, prev.t);
  e->t_kick = tk;
  e->pos = p0 + v * (tk - older.t);
  e->vel = (now.pos - e->pos) / std::max(now.t - tk, 1e-4);
  if (e->vel.norm() > p_.max_speed) e->vel = u;
}

bool KickDetector::pre_fit(const Sample* hist, int n, const Sample& before, Vec2* p0, Vec2* v,
                           double window) const {
  if (window < 0) window = p_.pre_window;
  // Least-squares line through the detections up to `before`.
  double st = 0, stt = 0;
  Vec2 sp = Vec2::Zero(), stp = Vec2::Zero();
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Sample& q = hist[i];
    if (q.t > before.t + 1e-9 || q.t < before.t - window) continue;
    const double x = q.t - before.t;
    st += x, stt += x * x, sp += q.pos, stp += x * q.pos, ++m;
  }
  if (m < p_.pre_samples) return false;
  const double den = m * stt - st * st;
  *v = den > 1e-12 ? Vec2((m * stp - st * sp) / den) : Vec2::Zero();
  *p0 = (sp - *v * st) / m;  // fitted position at before.t
  return true;
}

bool KickDetector::deviates(const Camera& c, const Sample& before, const Sample& now) {
  if (p_.min_deviation <= 0) return true;
  Vec2 p0, v;
  if (!pre_fit(c, before, &p0, &v) && !pre_fit(c, before, &p0, &v, p_.pre_window_hidden) &&
      !pre_fit(all_.data(), all_n_, before, &p0, &v, p_.pre_window_hidden))
    return true;  // too little history: the other validators decide
  if ((now.pos - (p0 + v * (now.t - before.t))).norm() > p_.min_deviation) return true;
  ++s_.no_deviation;
  return false;
}

std::optional<KickEvent> KickDetector::observe_release(Camera& c, const Sample& now,
                                                       const std::vector<FusedRobot>& robots) {
  Contact& ct = c.contact;
  auto robot_at = [&](const FusedRobot& r) { return Vec2(r.state.pos + r.state.vel * (now.t - r.state.t)); };
  // Anchor the cue at the robot nearest to the ball, if any is within contact_dist.
  auto anchor = [&](const FusedRobot& r, double d) {
    ct.active = true;
    ct.k.team = r.team;
    ct.k.id = r.id;
    ct.k.robot_t = now.t;
    ct.k.robot_pos = robot_at(r);
    ct.k.robot_vel = r.state.vel;
    ct.k.robot_heading = r.state.orientation + r.state.omega * (now.t - r.state.t);
    ct.k.has_heading = r.state.has_orientation;
    ct.k.before = now;
    ct.d0 = ct.d_last = d;
    ct.n_after = 0;
  };
  auto find_anchor = [&]() {
    ct.active = false;
    int best = -1;
    double bd = p_.contact_dist;
    for (int i = 0; i < static_cast<int>(robots.size()); ++i) {
      const double d = (now.pos - robot_at(robots[i])).norm();
      if (d < bd) bd = d, best = i;
    }
    if (best >= 0) anchor(robots[best], bd);
  };
  if (!ct.active) {
    find_anchor();
    return std::nullopt;
  }
  const FusedRobot* r = nullptr;
  for (const auto& o : robots)
    if (o.team == ct.k.team && o.id == ct.k.id) r = &o;
  if (!r) {
    find_anchor();
    return std::nullopt;
  }
  const Vec2 rp = robot_at(*r);
  const double d = (now.pos - rp).norm();
  if (ct.n_after == 0 && std::abs(d - ct.d0) < p_.release_settle) {
    // Still at the robot: the contact distance is a running mean (the newest
    // sample's distance would drift to the noise minimum).
    const double d0 = ct.d0 + 0.3 * (d - ct.d0);
    anchor(*r, d);
    ct.d0 = d0;
    return std::nullopt;
  }
  if (d < ct.d0) {
    if (d < p_.contact_dist) anchor(*r, d);  // closer than before: not leaving, start over here
    else find_anchor();
    return std::nullopt;
  }
  if (d < ct.d_last - p_.release_step_tol || now.t - ct.k.before.t > p_.release_window) {
    find_anchor();  // not leaving steadily: start over from this sample
    return std::nullopt;
  }
  ++ct.n_after;
  ct.d_last = d;
  if (ct.n_after < p_.release_samples) return std::nullopt;
  const Sample& rest = ct.k.before;
  const double span = now.t - rest.t;
  const Vec2 over_ground = (now.pos - rest.pos) / span;
  // Displacement relative to the robot (its own estimate at both times) against
  // the contact normal (robot centre to the ball at contact): a reflection off the
  // hull or a push by the front sends the ball out along it.
  const Vec2 rel_move = (now.pos - rp) - (rest.pos - ct.k.robot_pos);
  const Vec2 normal = rest.pos - ct.k.robot_pos;
  const double ang = std::abs(wrap_angle(angle_of(rel_move) - angle_of(normal)));
  const bool ok = (d - ct.d0) / span > p_.release_speed && over_ground.norm() > p_.release_min_ball_speed &&
                  over_ground.norm() < p_.max_speed && ang < p_.release_max_angle &&
                  now.t - last_kick_ >= p_.min_interval && rest.t - last_kick_ > p_.release_quiet;
  // A launch: along the normal the ball leaves faster over ground than it came
  // (a robot braking with the ball, or driving off it, lets it go at its old speed).
  Vec2 p_in, v_in;
  const Vec2 nh = normal.norm() > 1e-6 ? Vec2(normal.normalized()) : Vec2::UnitX();
  const bool gained = pre_fit(c, rest, &p_in, &v_in) && (over_ground - v_in).dot(nh) > p_.release_min_gain;
  if (!ok || !gained || !deviates(c, rest, now)) return std::nullopt;  // keep watching until the window closes
  KickEvent e = make_event(ct.k, c.hist[c.n - 1], now, c.id, false);
  last_kick_ = e.t_kick;
  ++s_.kicks;
  ++s_.releases;
  ct.active = false;
  return e;
}

std::optional<KickEvent> KickDetector::observe_launch(Camera& c, const Sample& now,
                                                      const std::vector<FusedRobot>& robots) {
  if (c.n < 1 || now.t - last_kick_ < p_.min_interval) return std::nullopt;
  // The contact just before the newest two detections first (the quickest answer),
  // then further back (slow launches need more detections to leave the track).
  const int k_max = std::clamp(p_.launch_max_after, 2, kMaxAfter);
  for (int k = 2; k <= k_max && k - 1 <= c.n; ++k)
    if (auto e = try_launch(c, now, robots, k)) return e;
  return std::nullopt;
}

std::optional<KickEvent> KickDetector::try_launch(Camera& c, const Sample& now, const std::vector<FusedRobot>& robots,
                                                  int k) {
  // The k detections since the contact: this camera's k - 1 newest, then `now`.
  std::array<Sample, kMaxAfter> post{};
  for (int i = 0; i < k - 1; ++i) post[i] = c.hist[c.n - (k - 1) + i];
  post[k - 1] = now;
  const Sample& first = post[0];  // the first detection off the track
  if (now.t - post[k - 2].t > p_.max_gap) return std::nullopt;
  // The contact sample (the last one on the track) and the track: this camera's, or
  // if it saw too little, all cameras' (the newest detection before `first`).
  Vec2 p_in, v_in;
  const Sample* rest = c.n >= k ? &c.hist[c.n - k] : nullptr;
  bool own = rest && pre_fit(c, *rest, &p_in, &v_in);
  if (!own) {
    rest = nullptr;
    for (int i = all_n_; i-- > 0;)
      if (all_[i].t < first.t - 1e-9) {
        rest = &all_[i];
        break;
      }
    if (!rest || !pre_fit(all_.data(), all_n_, *rest, &p_in, &v_in)) return std::nullopt;
  }
  // A longer gap (the robot hid the ball at the contact) only with a fitted line.
  const double max_gap = k >= 3 ? std::max(p_.max_gap, p_.launch_max_hidden) : p_.max_gap;
  if (first.t - rest->t > max_gap || rest->t - last_kick_ <= p_.release_quiet) return std::nullopt;
  // A track faster than any ball is no track (the ball was placed, or detections of
  // two balls mixed): nothing to leave.
  if (v_in.norm() > p_.max_speed) return std::nullopt;
  // The new motion: the line through the detections since the contact (position at
  // now.t, velocity); two detections define it, more must fit it.
  Vec2 q_now = now.pos, v_out = (now.pos - first.pos) / (now.t - first.t);
  if (k >= 3) {
    double st = 0, stt = 0;
    Vec2 sp = Vec2::Zero(), stp = Vec2::Zero();
    for (int i = 0; i < k; ++i) {
      const double x = post[i].t - now.t;
      st += x, stt += x * x, sp += post[i].pos, stp += x * post[i].pos;
    }
    const double den = k * stt - st * st;
    if (den < 1e-12) return std::nullopt;
    v_out = (k * stp - st * sp) / den;
    q_now = (sp - v_out * st) / k;
    for (int i = 0; i < k; ++i)
      if ((post[i].pos - (q_now + v_out * (post[i].t - now.t))).norm() > p_.launch_line_tol) return std::nullopt;
  }
  auto off = [&](const Sample& q) { return Vec2(q.pos - (p_in + v_in * (q.t - rest->t))); };
  if (k >= 3) {
    // The first of them must be nearer the new motion (the line through the later
    // ones) than the old track; else the contact came after it (the k - 1 case), and
    // fitting it into the new line would bend it and the back-tracked time.
    const Sample& a = post[1];
    const Vec2 va = (now.pos - a.pos) / (now.t - a.t);
    const double d_line = (first.pos - (a.pos + va * (first.t - a.t))).norm();
    if (off(first).norm() < d_line) return std::nullopt;
  }
  if (off(now).norm() < p_.launch_dev ||
      off(post[k - 2]).norm() < (own ? p_.launch_dev_first : p_.launch_dev_handover))
    return std::nullopt;
  const Vec2 dv = v_out - v_in;
  if (dv.norm() < p_.launch_min_gain || v_out.norm() > p_.max_speed) return std::nullopt;
  // The detections left the track the way the velocity changed: the last two, and any
  // earlier one that is clearly off it (one just after the contact is barely off).
  for (int i = 0; i < k; ++i) {
    const Vec2 o = off(post[i]);
    if (i < k - 2 && o.norm() < p_.launch_dev_first) continue;
    if (std::abs(wrap_angle(angle_of(o) - angle_of(dv))) > p_.launch_agree) return std::nullopt;
  }
  // Back-track: the time at which the new line is closest to the old track.
  const Vec2 d_rest = q_now + v_out * (rest->t - now.t) - p_in;
  double tk = rest->t - d_rest.dot(dv) / dv.squaredNorm();
  tk = std::clamp(tk, rest->t - 0.5 * (first.t - rest->t), first.t);
  const Vec2 kick_pos = p_in + v_in * (tk - rest->t);
  // The robot at the contact: nearest to the ball within contact_dist, and the
  // change points away from it. Where it was at rest->t (the last detection on the
  // track) or at the back-tracked kick time, whichever is nearer: when the robot hid
  // the ball from every camera while it drove up to it (a gap of several frames),
  // it touched the ball only at the kick, well after rest->t.
  const FusedRobot* who = nullptr;
  double bd = 1e9;
  Vec2 normal = Vec2::Zero();
  for (const auto& r : robots) {
    const Vec2 q_rest = r.state.pos + r.state.vel * (rest->t - r.state.t);
    const Vec2 q_kick = r.state.pos + r.state.vel * (tk - r.state.t);
    // Each distance less what an accelerating robot may be off its extrapolation.
    auto slack = [&](double t) { return 0.5 * p_.launch_robot_acc * (now.t - t) * (now.t - t); };
    const double d_r = (q_rest - p_in).norm() - slack(rest->t);
    const double d_k = p_.launch_robot_at_kick ? (q_kick - kick_pos).norm() - slack(tk) : 1e9;
    if (std::min(d_r, d_k) < std::min(bd, p_.contact_dist)) {
      bd = std::min(d_r, d_k);
      who = &r;
      normal = d_r <= d_k ? Vec2(p_in - q_rest) : Vec2(kick_pos - q_kick);
    }
  }
  if (!who) return std::nullopt;
  if (normal.norm() < 1e-6 || std::abs(wrap_angle(angle_of(dv) - angle_of(normal))) > p_.launch_max_angle)
    return std::nullopt;
  KickEvent e;
  e.t_detect = now.t;
  e.t_kick = tk;
  e.pos = kick_pos;
  e.vel = (now.pos - e.pos) / std::max(now.t - tk, 1e-4);
  if (e.vel.norm() > p_.max_speed) e.vel = v_out;
  e.team = who->team;
  e.robot_id = who->id;
  e.camera = c.id;
  last_kick_ = e.t_kick;
  ++s_.kicks;
  ++s_.launches;
  c.contact.active = false;
  return e;
}

std::optional<KickEvent> KickDetector::observe(std::uint32_t cam_id, double t, const Vec2& pos,
                                               const std::vector<FusedRobot>& robots) {
  Camera& c = camera(cam_id);
  if (c.n > 0 && (t <= c.hist[c.n - 1].t || t - c.hist[c.n - 1].t > p_.max_gap)) {
    if (t <= c.hist[c.n - 1].t) return std::nullopt;  // out of order or duplicate
    c.n = 0;                                            // gap: pairs no longer mean anything
    c.cand.active = false;
    c.contact.active = false;
  }
  // A history that starts now (after a gap, a reset or at a camera new to the ball).
  if (c.n == 0) c.after_gap = true;
  if (c.n >= p_.launch_max_after) c.after_gap = false;
  const Sample now{t, pos};
  std::optional<KickEvent> result;
  const double last_kick_before = last_kick_;
  const KickDetectorStats stats_before = s_;
  // Right after a long gap the launch cue first (see launch_first_after_gap).
  if (p_.launch && p_.launch_first_after_gap && c.after_gap) result = observe_launch(c, now, robots);
  if (c.n > 0 && !result) {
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
          result = make_event(c.cand, prev, now, cam_id, false);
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
          if ((sp > p_.instant_speed || two_pairs) && deviates(c, k.before, now)) {
            result = make_event(c.cand, prev, now, cam_id, !two_pairs);
            if (!two_pairs) backtrack_before_pair(c, now, &*result);
            last_kick_ = result->t_kick;
            ++s_.kicks;
            k.active = false;
          }
        }
      }
    }
  }
  // The launch and contact cues only for kicks the pair rules did not take.
  if (p_.launch && !result && !(p_.launch_first_after_gap && c.after_gap)) result = observe_launch(c, now, robots);
  if (p_.release && c.n > 0 && !result) result = observe_release(c, now, robots);
  // A kick back-tracked to before the last kick was detected, or detected within
  // min_interval of it, is that kick seen again, not a new one: after a long
  // back-track (across frames in which a robot hid the ball) min_interval after the
  // kick time ends while the ball is still leaving the robot.
  if (p_.same_kick_check && result &&
      (result->t_kick <= last_detect_ || result->t_detect - last_detect_ < p_.min_interval)) {
    last_kick_ = last_kick_before;
    s_ = stats_before;
    ++s_.same_kick;
    result.reset();
  }
  if (result) last_detect_ = result->t_detect;
  // Push into the short history.
  if (c.n == static_cast<int>(c.hist.size())) {
    std::rotate(c.hist.begin(), c.hist.begin() + 1, c.hist.end());
    --c.n;
  }
  c.hist[c.n++] = now;
  if (all_n_ == static_cast<int>(all_.size())) {
    std::rotate(all_.begin(), all_.begin() + 1, all_.end());
    --all_n_;
  }
  {
    // Cameras' frames arrive a little out of capture order: insert sorted.
    int i = all_n_;
    while (i > 0 && all_[i - 1].t > now.t) --i;
    if (i == 0 || all_[i - 1].t < now.t) {
      std::copy_backward(all_.begin() + i, all_.begin() + all_n_, all_.begin() + all_n_ + 1);
      all_[i] = now;
      ++all_n_;
    }
  }
  if (result) {
    // Other cameras' candidates for this kick are obsolete.
    for (auto& o : cams_) o.cand.active = false, o.contact.active = false;
  }
  return result;
}

}  // namespace sslkit::vision
