#include "vision/ball_fusion.hpp"

#include <algorithm>
#include <cmath>

namespace sslkit::vision {

BallFusion::BallFusion(const BallFusionParams& p, const BallParams& model, const CameraPositions& cams)
    : p_(p), model_(model), cams_(cams), detector_(p.kick) {}

CameraBallTracker& BallFusion::camera(std::uint32_t id) {
  for (auto& t : trackers_)
    if (t->camera() == id) return *t;
  trackers_.push_back(std::make_unique<CameraBallTracker>(p_.tracker, id));
  primary_uid_.push_back({id, 0});
  return *trackers_.back();
}

BallTrackerStats BallFusion::tracker_stats() const {
  BallTrackerStats s;
  for (const auto& t : trackers_) {
    s.detections += t->stats().detections;
    s.clutter += t->stats().clutter;
    s.new_tracks += t->stats().new_tracks;
    s.evicted += t->stats().evicted;
    s.retracted += t->stats().retracted;
  }
  return s;
}

Vec2 BallFusion::decel_for(std::uint64_t uid, const Vec2& vel, double dt) const {
  double a = std::abs(model_.acc_roll);
  // The kicked primary ball slides until the model's switch speed.
  if (kick_ && !kick_->info.chip && uid != 0) {
    for (const auto& pu : primary_uid_)
      if (pu.second == uid && vel.norm() > model_.k_switch * kick_->info.vel.head<2>().norm())
        a = std::abs(model_.acc_slide);
  }
  const double s = vel.norm();
  if (s < 1e-6) return Vec2::Zero();
  const double amax = dt > 0 ? s / dt : a;  // never decelerate past zero
  return -vel / s * std::min(a, amax);
}

double BallFusion::max_dv_for(std::uint32_t cam, std::uint64_t puid, const BallHypothesis& h, double dt,
                              const std::vector<FusedRobot>& robots) const {
  // Only the primary ball is bounded: other hypotheses (ghosts among them) may follow anything.
  if (h.uid != puid || !has_primary_) return kInf;
  // A kick still being classified may be a chip in flight, and a chip's hops are
  // seen through the camera's projection: no bound from ground motion.
  if (kick_ && (kick_->info.chip || !kick_->chip_final)) return kInf;
  const Vec2 v = h.vel();
  const Vec2 then = h.pos_at(h.t), now = h.pos_at(h.t + dt);
  // A robot that can have touched the ball within dt (at either end of the step).
  bool reach = false;
  for (const auto& r : robots) {
    const double lim = p_.robot_radius + p_.ball_radius + p_.contact_margin + (r.state.vel.norm() + v.norm()) * dt;
    const Vec2 r_then = r.state.pos - r.state.vel * dt;
    reach = reach || (r.state.pos - now).norm() < lim || (r_then - then).norm() < lim;
  }
  if (!reach) return 2 * v.norm() + p_.free_dv_margin;  // a wall or goal bounce at most reverses it
  if (!cams_.has(cam)) return kInf;
  const Vec3& c = cams_.pos(cam);
  const double height = c.z() - p_.chip.rest_height;
  if (height <= 0.1) return kInf;
  const double d = (then - c.head<2>()).norm() / height;
  return v.norm() + p_.max_launch_speed * std::sqrt(1 + d * d);
}

void BallFusion::update_trails(const CameraBallTracker& tr, std::uint32_t cam) {
  // Hypotheses this camera no longer has take their trails with them.
  trails_.erase(std::remove_if(trails_.begin(), trails_.end(),
                               [&](const Trail& x) {
                                 if (x.camera != cam) return false;
                                 for (const auto& h : tr.hypotheses())
                                   if (h.uid == x.uid) return false;
                                 return true;
                               }),
                trails_.end());
  const std::size_t cap = static_cast<std::size_t>(std::max(p_.replay_samples, 0));
  if (cap == 0) return;
  for (const auto& a : assoc_) {
    auto it = std::find_if(trails_.begin(), trails_.end(), [&](const Trail& x) { return x.uid == a.uid; });
    if (it == trails_.end()) {
      trails_.push_back({a.uid, cam, {}});
      it = trails_.end() - 1;
      it->s.reserve(cap);
    }
    auto& s = it->s;
    // A detection that took back the previous update (a false blob): that one is not the ball.
    if (a.t_retracted >= 0 && !s.empty() && s.back().t == a.t_retracted) s.pop_back();
    if (s.size() >= cap) s.erase(s.begin());
    s.push_back({a.t, a.raw, cam});
  }
}

std::optional<Vec2> BallFusion::expected(double t, std::uint32_t cam) const {
  if (!has_primary_) return std::nullopt;
  if (kick_ && kick_->info.chip) {
    const double tau = t - kick_->info.t_start;
    const ChipBall& c = kick_->info.trajectory.chip();
    if (tau >= 0 && c.airborne_at(tau)) {
      const Vec3 b = c.state_at(tau).pos;
      return cams_.has(cam) ? project_to_ground(b, cams_.pos(cam), p_.chip.rest_height) : Vec2(b.head<2>());
    }
    if (tau >= 0) return c.pos_at(tau);
  }
  const double dt = std::clamp(t - primary_seen_, 0.0, 0.3);
  return Vec2(primary_raw_ + primary_vel_ * dt);
}

bool BallFusion::merged(double t, Vec2* pos, Vec2* vel, double* newest) const {
  *newest = -1e300;
  const BallHypothesis* hs[CameraPositions::kMaxCameras];
  int n = 0;
  for (std::size_t i = 0; i < trackers_.size(); ++i) {
    const std::uint64_t uid = primary_uid_[i].second;
    if (!uid) continue;
    for (const auto& h : trackers_[i]->hypotheses())
      if (h.uid == uid && n < static_cast<int>(CameraPositions::kMaxCameras)) {
        hs[n++] = &h;
        *newest = std::max(*newest, h.t);
      }
  }
  double w_sum = 0;
  Vec2 p = Vec2::Zero(), v = Vec2::Zero();
  for (int i = 0; i < n; ++i) {
    const BallHypothesis& h = *hs[i];
    if (h.t < *newest - p_.merge_window) continue;
    const double dt = std::max(0.0, t - h.t);
    const Vec2 acc = decel_for(h.uid, h.vel(), dt);
    const double w = 1.0 / std::max(h.pos_var_at(t, p_.tracker.sigma_acc), 1e-12);
    p += w * (h.pos_at(t) + 0.5 * acc * dt * dt);
    v += w * (h.vel() + acc * dt);
    w_sum += w;
  }
  if (w_sum <= 0) return false;
  *pos = p / w_sum;
  *vel = v / w_sum;
  return pos->allFinite() && vel->allFinite();
}

void BallFusion::start_kick(const KickEvent& e, const std::vector<FusedRobot>& robots) {
  Kick k;
  k.info.event = e;
  // The kicked ball's detections before the detector confirmed the kick (in time
  // order; the current one is added by the caller), and the resting ball before it.
  const std::size_t nr = std::min(recent_n_, recent_.size());
  Vec2 rest = Vec2::Constant(kInf);
  double t_rest = e.t_kick;
  for (std::size_t i = nr; i-- > 0;) {
    const KickSample& x = recent_[(recent_n_ - 1 - i) % recent_.size()];
    if (x.t < e.t_kick) rest = x.pos, t_rest = x.t;
    else if (x.t < e.t_detect) k.samples.push_back(x);
  }
  // The kicker's line: of the robots holding the resting ball in their mouth (two
  // may, in a duel), the one whose line the ball took.
  k.prior = p_.kick_prior;
  double best = kInf;
  for (const auto& r : robots) {
    const double dt = t_rest - r.state.t;  // the robot where the ball rested
    const KickPrior c = kicker_line(p_.kick_prior, p_.kicker_mouth, rest, r.state.pos + r.state.vel * dt,
                                    r.state.orientation + r.state.omega * dt, r.state.vel, e.vel);
    const double d = c.has_line ? std::abs(c.deviation(e.vel)) : kInf;
    if (d < best) best = d, k.prior = c;
  }
  k.info.t_start = e.t_kick;
  k.t0 = e.t_kick;
  k.info.pos = e.pos;
  k.info.vel = Vec3(e.vel.x(), e.vel.y(), 0);
  const FlatBall f = FlatBall::kicked(e.pos, e.vel, model_);
  k.info.trajectory = BallTrajectory(f);
  k.info.t_stop = e.t_kick + f.stop_time();
  k.info.stop_pos = f.stop_pos();
  kick_ = std::move(k);
  ++s_.kicks;
  // The trackers of the primary ball must not lag behind the kick.
  for (std::size_t i = 0; i < trackers_.size(); ++i)
    if (BallHypothesis* h = trackers_[i]->find(primary_uid_[i].second)) {
      h->x.set_velocity(e.vel.x(), 0.5);
      h->y.set_velocity(e.vel.y(), 0.5);
    }
}

void BallFusion::end_kick() { kick_.reset(); }

void BallFusion::reset_detector() {
  detector_.reset();
  fed_t_.clear();
}

void BallFusion::refit_kick() {
  Kick& k = *kick_;
  KickInfo& info = k.info;
  const int n = static_cast<int>(k.samples.size());
  if (n >= 2 && n <= p_.flat.max_samples) {
    // The kick time is refined with the fit: the fitted start point must be the
    // kick position; a shift along the path is a time offset (speed x dt).
    for (int it = 0; it < (n <= 6 ? 3 : 1); ++it) {
      const Vec2 p0 = k.flat.ok ? k.flat.p0 : info.event.pos;
      const Vec2 v0 = k.flat.ok ? k.flat.v0 : info.event.vel;
      FlatKickFit f = fit_flat_kick_best(k.samples, k.t0, p0, v0, model_, p_.flat);
      if (!f.ok) break;
      k.flat = f;
      const double sp = f.v0.norm();
      if (sp < 0.3) break;
      const double shift = (f.p0 - info.event.pos).dot(f.v0 / sp);
      const double t_new = std::clamp(k.t0 - shift / sp, info.event.t_kick - p_.kick_time_adjust,
                                      info.event.t_kick + p_.kick_time_adjust);
      if (std::abs(t_new - k.t0) < 1e-4) break;
      k.t0 = t_new;
    }
  }
  if (!k.chip_final && n >= p_.chip_test.min_samples && cams_.count() > 0) {
    const Vec2 p0 = k.flat.ok ? k.flat.p0 : info.event.pos;
    const Vec2 v0 = k.flat.ok ? k.flat.v0 : info.event.vel;
    // A chip's kick time is its own fit's: the flat fit's (k.t0) drifts late on a
    // chip, the wrong model, and would drag the chip fit's search window off the
    // kick until the parabola no longer fits (a long chip dropped mid-flight).
    const double t_guess = info.chip && k.chip.ok ? std::clamp(k.chip.t0, info.event.t_kick - p_.kick_time_adjust,
                                                               info.event.t_kick + p_.kick_time_adjust)
                                                  : k.t0;
    const ChipTest ct = test_chip(k.samples, t_guess, p0, v0, k.prior, p_.tracker.sigma_pos, cams_, model_, p_.chip,
                                  p_.flat, p_.chip_test, info.chip);
    if (ct.chip) {
      k.chip = ct.chip_fit;
      if (!info.chip) ++s_.chips;
      info.chip = true;
    } else {
      info.chip = false;
    }
    const double t_last = k.samples.back().t;
    if (info.chip) {
      // After the first touchdown the hop model takes over; the fit is frozen.
      if (t_last > k.chip.t0 + 2 * k.chip.v0.z() / model_.gravity) k.chip_final = true;
    } else if (t_last - k.t0 > 0.4) {
      k.chip_final = true;  // a flat kick: long past any plausible first hop
    }
  }
  if (info.chip && k.chip.ok) {
    info.t_start = k.chip.t0;
    info.pos = k.chip.p0;
    info.vel = k.chip.v0;
    info.trajectory = BallTrajectory(k.chip.traj);
    info.rms = k.chip.rms;
    info.samples = k.chip.n;
  } else if (k.flat.ok) {
    info.t_start = k.flat.t0;
    info.pos = k.flat.p0;
    info.vel = Vec3(k.flat.v0.x(), k.flat.v0.y(), 0);
    info.trajectory = BallTrajectory(k.flat.traj);
    info.rms = k.flat.rms;
    info.samples = k.flat.n;
  }
  info.t_stop = info.t_start + info.trajectory.stop_time();
  info.stop_pos = info.trajectory.stop_pos();
}

void BallFusion::on_primary(std::uint32_t cam, double t, const Vec2& raw, const std::vector<FusedRobot>& robots) {
  primary_seen_ = t;
  primary_raw_ = raw;
  recent_[recent_n_++ % recent_.size()] = {t, raw, cam};
  attached_ = false;
  Vec2 mp, mv;
  double newest;
  if (merged(t, &mp, &mv, &newest)) primary_vel_ = mv;
  if (kick_) {
    Kick& k = *kick_;
    if (t - k.info.t_start > p_.kick_max_age || t > k.info.t_stop + 0.5) {
      end_kick();
    } else if (t > k.info.event.t_kick) {
      // A detection far from the fitted path twice in a row: the ball was touched.
      const double tau = t - k.info.t_start;
      Vec2 pred = k.info.trajectory.pos_at(std::max(0.0, tau));
      if (k.info.chip && k.info.trajectory.chip().airborne_at(tau) && cams_.has(cam))
        pred = project_to_ground(k.info.trajectory.state_at(tau).pos, cams_.pos(cam), p_.chip.rest_height);
      // Until chip vs flat is settled the flat path may be the wrong model: only
      // then does a far detection mean a touch.
      const bool settled = k.chip_final || static_cast<int>(k.samples.size()) >= p_.kick_settle_samples;
      const double dev = (pred - raw).norm();
      const bool off = settled && k.samples.size() >= 3 && dev > p_.kick_max_rms;
      k.off_count = off ? k.off_count + 1 : 0;
      // The hops after the first touchdown are extrapolated from the first one: a
      // damping or spin the model does not know shows up as a growing offset, well
      // before it reaches kick_max_rms. Then the ground trackers are the better guess.
      const bool later_hops = k.info.chip && k.chip_final && k.info.trajectory.chip().hops() > 0 &&
                              tau > k.info.trajectory.chip().touchdown_time(0);
      k.hop_off = later_hops && dev > p_.hop_max_dev ? k.hop_off + 1 : 0;
      if (k.hop_off >= 2) k.hops_trusted = false;
      if (k.off_count >= 2) {
        ++s_.kicks_ended_by_fit;
        end_kick();
      } else {
        k.samples.push_back({t, raw, cam});
        refit_kick();
      }
    }
  }
  const bool flying = kick_ && kick_->info.chip && kick_->info.trajectory.chip().airborne_at(t - kick_->info.t_start);
  if (!flying) {
    const std::size_t need = static_cast<std::size_t>(std::max({p_.kick_min_history, p_.kick_short_history, 0}));
    if (fed_t_.size() < need) fed_t_.push_back(t);
    auto ev = detector_.observe(cam, t, raw, robots);
    // Detections fed before the kick time (counted up to `need`).
    std::size_t before = 0;
    while (ev && before < fed_t_.size() && fed_t_[before] < ev->t_kick) ++before;
    if (ev && (before < static_cast<std::size_t>(std::max(p_.kick_min_history, 0)) ||
               (before < static_cast<std::size_t>(std::max(p_.kick_short_history, 0)) &&
                ev->vel.norm() < p_.kick_short_min_speed))) {
      ++s_.kicks_without_history;
      ev.reset();
    }
    if (ev) {
      start_kick(*ev, robots);
      kick_->samples.push_back({t, raw, cam});
    }
  }
}

void BallFusion::process(const CameraFrame& f, const std::vector<FusedRobot>& robots) {
  const double t = f.t;
  CameraBallTracker& tr = camera(f.camera);
  std::size_t ci = 0;
  while (trackers_[ci].get() != &tr) ++ci;
  tr.expire(t);
  assoc_.clear();
  std::uint64_t& puid = primary_uid_[ci].second;
  const std::uint64_t puid_before = puid;
  tr.process(
      t, f.balls, &next_uid_, [this](std::uint64_t uid, const Vec2& vel, double dt) { return decel_for(uid, vel, dt); },
      [&](const BallHypothesis& h, double dt) { return max_dv_for(f.camera, puid_before, h, dt, robots); }, &assoc_);
  if (puid && !tr.find(puid)) puid = 0;
  update_trails(tr, f.camera);

  // Lost: unseen too long and not hidden at a robot.
  if (has_primary_ && ((!attached_ && t - primary_seen_ > p_.lost_after) ||
                       (attached_ && t - primary_seen_ > p_.hidden_timeout))) {
    has_primary_ = false;
    attached_ = false;
    for (auto& pu : primary_uid_) pu.second = 0;
    reset_detector();
    end_kick();
  }

  // The primary has been gone for a while but another established ball is in
  // plain view (away from any robot): the ball was moved (placement, a new
  // scenario) and that is it now.
  std::uint64_t dropped = 0;  // this camera's primary hypothesis, if the switch below dropped it
  if (has_primary_ && t - primary_seen_ > p_.switch_after) {
    for (const auto& a : assoc_) {
      const BallHypothesis* h = tr.find(a.uid);
      if (!h || h->updates < static_cast<std::uint32_t>(p_.switch_updates)) continue;
      bool at_robot = false;
      for (const auto& r : robots)
        at_robot = at_robot || (r.state.pos - a.raw).norm() < p_.robot_radius + p_.ball_radius + p_.contact_margin;
      if (at_robot) continue;
      dropped = puid;
      has_primary_ = false;
      attached_ = false;
      for (auto& pu : primary_uid_) pu.second = 0;
      break;
    }
  }

  const BallAssociation* pick = nullptr;
  if (has_primary_) {
    Vec2 e = *expected(t, f.camera);
    if (attached_) {
      for (const auto& r : robots)
        if (r.team == att_team_ && r.id == att_id_) e = r.state.pos + rotate(att_offset_, r.state.orientation);
    }
    const double unseen = std::max(0.0, t - primary_seen_);
    const double radius = std::clamp(p_.search_radius + p_.search_speed * std::max(0.0, unseen - 0.02),
                                     p_.search_radius, p_.search_max);
    double bd = radius;
    for (const auto& a : assoc_) {
      const double d = (a.raw - e).norm();
      if (a.uid == puid && d < radius) {
        pick = &a;
        break;
      }
      // A detection the primary's own hypothesis on this camera did not take (a
      // ghost or a pink blob in a frame that missed the ball) moves the primary
      // only once its own hypothesis is confirmed by further detections.
      // So does a detection beyond the base radius on a camera where the primary has no
      // hypothesis: one ghost 1.8 m from a ball the cameras had lost became the ball
      // for 0.18 s (seed 78 at 735.67 s) while the real one, placed 5 m away, matured.
      if (a.uid != puid && (puid || d > p_.search_radius)) {
        const BallHypothesis* h = tr.find(a.uid);
        if (!h || h->updates < static_cast<std::uint32_t>(p_.tracker.mature_updates)) continue;
      }
      if (d < bd) bd = d, pick = &a;
    }
    // The primary's own hypothesis on this camera took a detection the primary
    // cannot be at (outside the search radius: a blob after this camera lost the
    // ball at a seam, while the other cameras follow it): that hypothesis no
    // longer follows the primary, and must not pull the merged ball there.
    if (puid && !pick)
      for (const auto& a : assoc_)
        if (a.uid == puid) {
          puid = 0;
          break;
        }
  } else {
    // A new primary: the most established hypothesis seen in this frame.
    std::uint32_t best = 0;
    for (const auto& a : assoc_) {
      const BallHypothesis* h = tr.find(a.uid);
      if (h && h->updates >= static_cast<std::uint32_t>(p_.tracker.mature_updates) && h->updates > best)
        best = h->updates, pick = &a;
    }
    if (pick) {
      has_primary_ = true;
      ++s_.primary_changes;
      for (auto& pu : primary_uid_) pu.second = 0;
      reset_detector();
      end_kick();
      // The detector has not seen this ball yet: its hypothesis' earlier detections
      // (a ball placed at a kicker and kicked before it became the primary). Not
      // when the switch dropped this very hypothesis and took it again (a ball
      // hidden at a robot, seen again): across that gap the detector's back-tracked
      // kick time is not reliable yet (seed 26 at 895.93 s: 77 ms early, a false kick).
      puid = pick->uid;
      for (const auto& x : trails_)
        if (x.uid == pick->uid && x.uid != dropped)
          for (const auto& d : x.s)
            if (d.t < t) {
              ++s_.replayed;
              on_primary(d.camera, d.t, d.pos, robots);
            }
    }
  }
  if (pick) {
    puid = pick->uid;
    on_primary(f.camera, t, pick->raw, robots);
  }
}

void BallFusion::state(double t, const std::vector<FusedRobot>& robots, BallOutput* out) {
  out->balls.clear();
  out->kick.reset();
  if (kick_) out->kick = kick_->info;
  if (!has_primary_) return;
  const double unseen = std::max(0.0, t - primary_seen_);
  FusedBall b;
  b.last_seen = primary_seen_;
  bool ok = false;
  if (kick_ && kick_->info.chip && kick_->hops_trusted &&
      kick_->info.trajectory.chip().airborne_at(t - kick_->info.t_start)) {
    const BallKinematics k = kick_->info.trajectory.state_at(std::max(0.0, t - kick_->info.t_start));
    b.pos = k.pos;
    b.vel = k.vel;
    b.airborne = true;
    ok = true;
  } else {
    Vec2 pos, vel;
    double newest;
    if (merged(t, &pos, &vel, &newest)) {
      if (unseen > 0.1) {
        // Unseen for a while: the model carries it (it stops by itself).
        const double t_seen = primary_seen_ + 0.1;
        Vec2 p0, v0;
        double nn;
        if (merged(t_seen, &p0, &v0, &nn)) {
          const FlatBall f = FlatBall::rolling(p0, v0, model_);
          pos = f.pos_at(t - t_seen);
          vel = f.vel_at(t - t_seen);
        }
      }
      b.pos = Vec3(pos.x(), pos.y(), 0);
      b.vel = Vec3(vel.x(), vel.y(), 0);
      ok = true;
    }
    // Contact: a ball that vanished next to a robot stays with that robot.
    if (!attached_ && unseen > p_.occlusion_delay) {
      const double reach = p_.robot_radius + p_.ball_radius + p_.contact_margin;
      double bd = reach;
      for (const auto& r : robots) {
        const double d = (r.state.pos - primary_raw_).norm();
        if (d < bd) {
          bd = d;
          attached_ = true;
          att_team_ = r.team;
          att_id_ = r.id;
          att_offset_ = rotate(primary_raw_ - r.state.pos, -r.state.orientation);
        }
      }
      if (attached_) ++s_.attached;
    }
    if (attached_) {
      bool found = false;
      for (const auto& r : robots)
        if (r.team == att_team_ && r.id == att_id_) {
          const Vec2 off = rotate(att_offset_, r.state.orientation);
          const Vec2 p = r.state.pos + off;
          const Vec2 v = r.state.vel + r.state.omega * Vec2(-off.y(), off.x());
          b.pos = Vec3(p.x(), p.y(), 0);
          b.vel = Vec3(v.x(), v.y(), 0);
          b.attached = true;
          b.robot_team = r.team;
          b.robot_id = r.id;
          found = ok = true;
        }
      if (!found) attached_ = false;
    }
    if (!attached_ && unseen > p_.lost_after) ok = false;
  }
  b.visibility = unseen < 0.03 ? 1.0 : std::clamp(1.0 - (unseen - 0.03) / 0.3, 0.0, 1.0);
  if (b.attached) b.visibility = std::min(b.visibility, 0.5);
  if (ok && b.pos.allFinite() && b.vel.allFinite()) out->balls.push_back(b);

  // Further balls: established hypotheses that are not the primary nor duplicates.
  for (std::size_t i = 0; i < trackers_.size() && static_cast<int>(out->balls.size()) < p_.max_balls; ++i) {
    for (const auto& h : trackers_[i]->hypotheses()) {
      if (h.uid == primary_uid_[i].second || t - h.t > 0.1 ||
          h.updates < static_cast<std::uint32_t>(p_.tracker.mature_updates))
        continue;
      const Vec2 p = h.pos_at(t);
      bool dup = false;
      for (const auto& o : out->balls) dup = dup || (o.pos.head<2>() - p).norm() < p_.duplicate_dist;
      if (dup || !p.allFinite() || !h.vel().allFinite()) continue;
      FusedBall x;
      x.pos = Vec3(p.x(), p.y(), 0);
      x.vel = Vec3(h.vel().x(), h.vel().y(), 0);
      x.visibility = 1;
      x.last_seen = h.t;
      out->balls.push_back(x);
      if (static_cast<int>(out->balls.size()) >= p_.max_balls) break;
    }
  }
}

}  // namespace sslkit::vision
