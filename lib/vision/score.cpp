#include "vision/score.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "model/ball_model.hpp"
#include "ssl_vision_wrapper_tracked.pb.h"
#include "sslkit.pb.h"

namespace sslkit::vision {
namespace {

std::uint32_t key_of(const RobotId& id) { return (id.team() == ::BLUE ? 1000u : 0u) + id.id(); }

bool finite3(const Vector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
bool finite2(const Vector2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double i = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(i)), hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (i - static_cast<double>(lo));
}

// TrackerWrapperPacket -> the WorldState fields the scorer reads.
void tracked_to_world(const TrackerWrapperPacket& p, WorldState* w) {
  const TrackedFrame& f = p.tracked_frame();
  w->set_t(f.timestamp());
  for (const auto& b : f.balls()) {
    BallState* o = w->add_balls();
    *o->mutable_pos() = b.pos();
    if (b.has_vel()) *o->mutable_vel() = b.vel();
    o->set_airborne(b.pos().z() > 0.01f);
  }
  for (const auto& r : f.robots()) {
    RobotState* o = w->add_robots();
    *o->mutable_id() = r.robot_id();
    *o->mutable_pos() = r.pos();
    o->set_orientation(r.orientation());
    if (r.has_vel()) *o->mutable_vel() = r.vel();
  }
  if (f.has_kicked_ball()) {
    const KickedBall& k = f.kicked_ball();
    Kick* o = w->mutable_kick();
    o->set_t_start(k.start_timestamp());
    *o->mutable_pos() = k.pos();
    *o->mutable_vel() = k.vel();
    o->set_chip(k.vel().z() > 0.01f);
  }
}

}  // namespace

void ErrorStats::finish(double lim) {
  n = samples.size();
  if (n == 0) return;
  double ss = 0;
  for (double e : samples) ss += e * e, max = std::max(max, e), catastrophic += e > lim;
  rmse = std::sqrt(ss / static_cast<double>(n));
  median = quantile(samples, 0.5);
  p95 = quantile(samples, 0.95);
  samples.clear();
  samples.shrink_to_fit();
}

void VisionScorer::add_truth(const WorldState& w) {
  if (!std::isfinite(w.t())) return;
  if (!truth_.empty() && w.t() <= truth_.back().t) return;  // keep time strictly increasing
  Truth t;
  t.t = w.t();
  t.has_ball = w.balls_size() > 0;
  if (t.has_ball) {
    const auto& b = w.balls(0);
    t.ball = Vec3(b.pos().x(), b.pos().y(), b.pos().z());
    t.ball_vel = Vec3(b.vel().x(), b.vel().y(), b.vel().z());
  }
  for (const auto& r : w.robots())
    t.robots.push_back({key_of(r.id()), Vec2(r.pos().x(), r.pos().y()), Vec2(r.vel().x(), r.vel().y()),
                        static_cast<double>(r.orientation()), static_cast<double>(r.vel_angular()), 0.0});
  if (!truth_.empty()) {
    // Acceleration from the previous sample (the truth has no acceleration field).
    const Truth& prev = truth_.back();
    const double dt = std::max(t.t - prev.t, 1e-6);
    for (auto& r : t.robots)
      for (const auto& q : prev.robots)
        if (q.key == r.key) r.accel = (r.vel - q.vel).norm() / dt;
  }
  truth_.push_back(std::move(t));
  ++s_.truth_samples;
}

bool VisionScorer::truth_at(double t, Truth* out, double* accel) const {
  if (truth_.size() < 2 || t < truth_.front().t || t > truth_.back().t) return false;
  auto it = std::upper_bound(truth_.begin(), truth_.end(), t, [](double x, const Truth& s) { return x < s.t; });
  if (it == truth_.end()) it = truth_.end() - 1;
  if (it == truth_.begin()) it = truth_.begin() + 1;
  const Truth& b = *it;
  const Truth& a = *(it - 1);
  const double u = std::clamp((t - a.t) / std::max(b.t - a.t, 1e-9), 0.0, 1.0);
  *out = a;
  out->t = t;
  out->has_ball = a.has_ball && b.has_ball;
  if (out->has_ball) {
    out->ball = a.ball + u * (b.ball - a.ball);
    out->ball_vel = a.ball_vel + u * (b.ball_vel - a.ball_vel);
    *accel = (b.ball_vel.head<2>() - a.ball_vel.head<2>()).norm() / std::max(b.t - a.t, 1e-9);
  }
  for (auto& r : out->robots) {
    for (const auto& rb : b.robots)
      if (rb.key == r.key) {
        r.pos = r.pos + u * (rb.pos - r.pos);
        r.vel = r.vel + u * (rb.vel - r.vel);
        r.orient = wrap_angle(r.orient + u * wrap_angle(rb.orient - r.orient));
      }
  }
  return true;
}

bool VisionScorer::truth_continuous(double t0, double t1, double max_gap) const {
  if (truth_.empty() || t0 < truth_.front().t || t1 > truth_.back().t) return false;
  auto it = std::upper_bound(truth_.begin(), truth_.end(), t0, [](double x, const Truth& s) { return x < s.t; });
  for (; it != truth_.end() && (it - 1)->t < t1; ++it)
    if (it->t - (it - 1)->t > max_gap) return false;
  for (double tj : teleports_)
    if (tj > t0 && tj <= t1) return false;
  return true;
}

void VisionScorer::find_true_kicks() {
  kicks_found_ = true;
  for (std::size_t i = 1; i < truth_.size(); ++i) {
    const Truth& a = truth_[i - 1];
    const Truth& b = truth_[i];
    if (!a.has_ball || !b.has_ball) continue;
    const double dt = b.t - a.t;
    // Faster than any kick: the ball was placed.
    if ((b.ball - a.ball).norm() > 0.05 + 10 * dt) teleports_.push_back(b.t);
  }
  for (std::size_t i = 1; i < truth_.size(); ++i) {
    const Truth& a = truth_[i - 1];
    const Truth& b = truth_[i];
    if (!a.has_ball || !b.has_ball) continue;
    const double va = a.ball_vel.norm(), vb = b.ball_vel.norm();
    // A launch speeds the ball up; a deflection changes its velocity as much
    // without speeding it up (a ball bouncing off a robot).
    const bool launch = vb >= va + o_.kick_jump;
    if (!launch && (b.ball_vel - a.ball_vel).norm() < o_.kick_jump) continue;
    // A kick comes from a robot: the ball was next to one.
    bool near = false;
    for (const auto& r : a.robots) near = near || (r.pos - a.ball.head<2>()).norm() < o_.kick_robot_dist;
    if (!near) continue;
    const double dt = b.t - a.t;
    const Vec3 moved = b.ball - (a.ball + a.ball_vel * dt);
    const double dv = std::max((b.ball_vel - a.ball_vel).norm(), 0.1);
    const double tk = std::clamp(b.t - moved.norm() / dv, a.t, b.t);
    // One kick, several samples; a launch right after a deflection is that launch.
    bool replace = false;
    if (!s_.kicks.empty() && tk - s_.kicks.back().t_true < 0.1) {
      if (!(launch && s_.kicks.back().deflection)) continue;
      replace = true;
    }
    KickScore k;
    k.t_true = tk;
    k.speed = vb;
    k.deflection = !launch;
    // Which robot, and was it its kicker (ScoreOptions)? The launching robot is
    // the one nearest the ball right after the jump.
    const TruthRobot* who = nullptr;
    double wd = 1e9;
    for (const auto& r : b.robots)
      if ((r.pos - b.ball.head<2>()).norm() < wd) wd = (r.pos - b.ball.head<2>()).norm(), who = &r;
    k.collision = true;
    if (who) {
      k.robot = who->key;
      const Vec2 h = unit(who->orient);
      const Vec2 rel = b.ball.head<2>() - who->pos;
      const Vec2 vrel = b.ball_vel.head<2>() - who->vel;
      const double ahead = rel.dot(h), lateral = std::abs(rel.x() * h.y() - rel.y() * h.x());
      const bool along = vrel.norm() > 1e-3 && std::abs(wrap_angle(angle_of(vrel) - who->orient)) <= o_.kicker_angle;
      k.collision = !(along && ahead >= o_.kicker_ahead && lateral <= o_.kicker_lateral);
    }
    k.chip = b.ball_vel.z() > 0.1 || b.ball.z() > 0.005;
    k.apex = k.chip ? b.ball_vel.z() * b.ball_vel.z() / (2 * kGravity) + b.ball.z() : 0.0;
    if (replace) s_.kicks.pop_back(), true_kick_times_.pop_back();
    s_.kicks.push_back(k);
    true_kick_times_.push_back(tk);
  }
}

void VisionScorer::score_world(const WorldState& w) {
  if (!kicks_found_) find_true_kicks();
  ++s_.outputs;
  const double t = w.t();
  // Non-finite values anywhere (the bar: none, ever).
  if (!std::isfinite(t)) ++s_.nan_values;
  for (const auto& b : w.balls()) s_.nan_values += !finite3(b.pos()) + !finite3(b.vel());
  for (const auto& r : w.robots())
    s_.nan_values += !finite2(r.pos()) + !finite2(r.vel()) + !std::isfinite(r.orientation());
  if (!std::isfinite(t)) return;
  // Kicks seen in the output.
  if (w.has_kick() && std::isfinite(w.kick().t_start())) {
    const double ts = w.kick().t_start();
    OutKick* k = nullptr;
    for (auto& o : out_kicks_)
      if (std::abs(o.t_start - ts) < 0.05) k = &o;
    if (!k) {
      out_kicks_.push_back({t, ts, {}});
      k = &out_kicks_.back();
    }
    k->t_start = ts;
    k->chip.push_back({t, w.kick().chip()});
  }
  Truth tr;
  double accel = 0;
  if (!truth_at(t, &tr, &accel)) return;
  // Ball, by regime.
  if (tr.has_ball) {
    if (w.balls_size() == 0) {
      ++s_.missing_ball;
    } else if (finite3(w.balls(0).pos())) {
      const auto& b = w.balls(0);
      const Vec3 p(b.pos().x(), b.pos().y(), b.pos().z());
      bool settle = false;
      for (double tk : true_kick_times_) settle = settle || (t >= tk && t < tk + o_.kick_settle);
      // The simulator moved the ball by hand (a scenario reset): not a tracking error.
      for (double tj : teleports_) settle = settle || (t >= tj - 0.01 && t < tj + o_.teleport_settle);
      if (settle) ++s_.teleport_excluded;
      double near = 1e9;
      for (const auto& r : tr.robots) near = std::min(near, (r.pos - tr.ball.head<2>()).norm());
      std::string regime;
      if (tr.ball.z() > 0.01) regime = "airborne";
      else if (near < o_.near_robot) regime = "near robot";
      else if (tr.ball_vel.head<2>().norm() < o_.static_speed) regime = "static";
      else if (accel > o_.slide_accel) regime = "sliding";
      else regime = "rolling";
      const double e = regime == "airborne" ? (p - tr.ball).norm() : (p.head<2>() - tr.ball.head<2>()).norm();
      if (!settle) {
        s_.ball[regime].add(e, t);
        s_.ball["all"].add(e, t);
        if (o_.cameras.count() >= 2) {
          double d1 = 1e9, d2 = 1e9;
          for (std::uint32_t c = 0; c < CameraPositions::kMaxCameras; ++c) {
            if (!o_.cameras.has(c)) continue;
            const double d = (o_.cameras.pos(c).head<2>() - tr.ball.head<2>()).norm();
            if (d < d1) d2 = d1, d1 = d;
            else if (d < d2) d2 = d;
          }
          if (d2 - d1 < o_.seam_width && regime != "airborne") s_.ball["camera seam"].add(e, t);
        }
      }
    }
  }
  // Robots.
  for (const auto& r : w.robots()) {
    if (!finite2(r.pos()) || !std::isfinite(r.orientation())) continue;
    const std::uint32_t key = key_of(r.id());
    const Vec2 p(r.pos().x(), r.pos().y());
    const TruthRobot* own = nullptr;
    for (const auto& x : tr.robots)
      if (x.key == key) own = &x;
    if (!own) {
      ++s_.ghost_robots;
      continue;
    }
    const double e = (p - own->pos).norm();
    // A swap: far from its own truth, on top of another robot.
    bool swap = false;
    if (e > o_.swap_dist)
      for (const auto& x : tr.robots) swap = swap || (x.key != key && (x.pos - p).norm() < o_.swap_dist * 0.5);
    bool& was = swapping_[key];
    if (swap) {
      ++s_.swap_frames;
      if (!was) ++s_.id_swaps;
    }
    was = swap;
    if (swap) continue;
    s_.robot_pos.add(e, t);
    (own->accel > o_.robot_accel ? s_.robot_pos_maneuver : s_.robot_pos_steady).add(e);
    const double eo = std::abs(wrap_angle(static_cast<double>(r.orientation()) - own->orient));
    s_.robot_orient.add(eo);
    (std::abs(own->omega) > o_.turning_rate ? s_.robot_orient_turning : s_.robot_orient_steady).add(eo);
    if (r.has_vel() && finite2(r.vel())) s_.robot_vel.add((Vec2(r.vel().x(), r.vel().y()) - own->vel).norm());
  }
}

void VisionScorer::add_output(const Envelope& env) {
  if (env.has_world()) {
    score_world(env.world());
  } else if (env.has_tracked() && env.tracked().has_tracked_frame()) {
    WorldState w;
    tracked_to_world(env.tracked(), &w);
    score_world(w);
  }
}

VisionScore VisionScorer::finish() {
  if (!kicks_found_) find_true_kicks();
  const double frame = 1.0 / o_.camera_rate;
  std::sort(detections_.begin(), detections_.end());
  std::vector<bool> used(out_kicks_.size(), false);
  std::vector<double> delays, delays_kicker, delays_collision;
  for (auto& k : s_.kicks) {
    // The first output kick whose start matches this one.
    for (std::size_t i = 0; i < out_kicks_.size(); ++i) {
      const OutKick& o = out_kicks_[i];
      if (used[i] || std::abs(o.t_start - k.t_true) > 0.05 || o.t_first < k.t_true - 0.02 ||
          o.t_first > k.t_true + 0.5)
        continue;
      used[i] = true;
      k.detected = true;
      k.delay_frames = (o.t_first - k.t_true) / frame;
      const double t_read = k.t_true + o_.chip_frames * frame;
      for (const auto& c : o.chip) {
        if (c.first <= k.t_true + 0.5 && c.second) k.ever_chip = true;
        if (!k.chip_at_frames && c.first >= t_read) k.chip_at_frames = c.second;
      }
      break;
    }
    if (k.deflection) {
      if (k.speed >= o_.min_kick_speed) ++s_.deflection_counted, s_.deflection_detected += k.detected;
      continue;  // not a kick: no recall bar, no chip classification
    }
    if (k.speed >= o_.min_kick_speed && !detections_.empty()) {
      // The end of this kick's scenario: the truth stops, has a gap or the ball is placed.
      auto it = std::upper_bound(truth_.begin(), truth_.end(), k.t_true, [](double x, const Truth& s) { return x < s.t; });
      double t_end = it == truth_.end() ? k.t_true : (it - 1)->t;
      for (; it != truth_.end() && it->t - t_end <= 0.04 && t_end < k.t_true + 0.5; ++it) t_end = it->t;
      for (double tj : teleports_)
        if (tj > k.t_true && tj < t_end) t_end = tj;
      if (t_end < k.t_true + 0.5) {
        const auto n = std::lower_bound(detections_.begin(), detections_.end(), t_end + 1e-9) -
                       std::upper_bound(detections_.begin(), detections_.end(), k.t_true);
        if (n < o_.min_kick_detections) {
          ++s_.kicks_unreadable;
          if (k.chip && k.apex >= o_.chip_apex) ++s_.chips_unreadable;
          continue;
        }
      }
    }
    if (k.speed >= o_.min_kick_speed) {
      ++s_.kicks_counted;
      ++(k.collision ? s_.collision_counted : s_.kicker_counted);
      if (k.detected) {
        ++s_.kicks_detected, delays.push_back(k.delay_frames);
        ++(k.collision ? s_.collision_detected : s_.kicker_detected);
        (k.collision ? delays_collision : delays_kicker).push_back(k.delay_frames);
      }
    }
    if (k.chip && k.apex >= o_.chip_apex) {
      // Read time beyond the end of this flight in the truth: nothing to classify (4 truth samples).
      if (!truth_continuous(k.t_true, k.t_true + o_.chip_frames * frame, 0.04)) {
        ++s_.chips_unreadable;
        continue;
      }
      ++s_.chips_counted;
      if (k.chip_at_frames.value_or(false)) ++s_.chips_correct;
    } else if (!k.chip && k.speed >= o_.min_kick_speed) {
      ++s_.flats_counted;
      if (k.ever_chip) ++s_.flats_called_chip;
    }
  }
  for (std::size_t i = 0; i < out_kicks_.size(); ++i) {
    if (used[i]) continue;
    ++s_.false_kicks;
    // What the truth did around it.
    FalseKick f;
    f.t_start = out_kicks_[i].t_start;
    f.t_first = out_kicks_[i].t_first;
    Truth tr;
    double acc;
    f.robot_dist = 1e9;
    if (truth_at(f.t_start, &tr, &acc) && tr.has_ball)
      for (const auto& r : tr.robots) f.robot_dist = std::min(f.robot_dist, (r.pos - tr.ball.head<2>()).norm());
    if (truth_at(f.t_start - 0.05, &tr, &acc) && tr.has_ball) f.speed_before = tr.ball_vel.norm();
    if (truth_at(f.t_start + 0.1, &tr, &acc) && tr.has_ball) f.speed_after = tr.ball_vel.norm();
    auto it = std::lower_bound(truth_.begin(), truth_.end(), f.t_start - 0.05,
                               [](const Truth& x, double v) { return x.t < v; });
    for (; it != truth_.end() && it + 1 != truth_.end() && it->t < f.t_start + 0.1; ++it)
      if (it->has_ball && (it + 1)->has_ball)
        f.max_dv = std::max(f.max_dv, static_cast<double>((((it + 1)->ball_vel - it->ball_vel).norm())));
    s_.false_kick_list.push_back(f);
  }
  s_.kick_delay_median = quantile(delays, 0.5);
  s_.kick_delay_p95 = quantile(delays, 0.95);
  auto ratio = [](std::uint64_t a, std::uint64_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  s_.kick_recall = ratio(s_.kicks_detected, s_.kicks_counted);
  s_.kicker_recall = ratio(s_.kicker_detected, s_.kicker_counted);
  s_.collision_recall = ratio(s_.collision_detected, s_.collision_counted);
  s_.kicker_delay_median = quantile(delays_kicker, 0.5);
  s_.collision_delay_median = quantile(delays_collision, 0.5);
  for (auto& [name, e] : s_.ball) e.finish(o_.catastrophic);
  s_.robot_pos.finish(o_.catastrophic);
  s_.robot_orient.finish(1e9);
  s_.robot_orient_turning.finish(1e9);
  s_.robot_orient_steady.finish(1e9);
  s_.robot_pos_maneuver.finish(o_.catastrophic);
  s_.robot_pos_steady.finish(o_.catastrophic);
  s_.robot_vel.finish(1e9);
  return s_;
}

std::string score_table(const VisionScore& s) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << "outputs " << s.outputs << ", truth samples " << s.truth_samples << ", non-finite values " << s.nan_values
    << "\n\n";
  o << "ball position error [mm]\n";
  o << "  regime        n       rmse   median   p95      max      >0.3m\n";
  for (const char* name : {"static", "rolling", "sliding", "airborne", "near robot", "camera seam", "all"}) {
    auto it = s.ball.find(name);
    if (it == s.ball.end()) continue;
    const ErrorStats& e = it->second;
    char line[200];
    std::snprintf(line, sizeof line, "  %-12s %7llu %8.2f %8.2f %8.2f %8.1f %6llu\n", name,
                  static_cast<unsigned long long>(e.n), e.rmse * 1e3, e.median * 1e3, e.p95 * 1e3, e.max * 1e3,
                  static_cast<unsigned long long>(e.catastrophic));
    o << line;
  }
  o << "  outputs without a ball while the truth has one: " << s.missing_ball
    << "; samples left out after the simulator placed the ball: " << s.teleport_excluded << "\n\n";
  char line[300];
  std::snprintf(line, sizeof line,
                "robots: n %llu, position rmse %.2f mm (median %.2f, p95 %.2f, max %.1f), orientation rmse %.2f mrad, "
                "velocity rmse %.0f mm/s\n",
                static_cast<unsigned long long>(s.robot_pos.n), s.robot_pos.rmse * 1e3, s.robot_pos.median * 1e3,
                s.robot_pos.p95 * 1e3, s.robot_pos.max * 1e3, s.robot_orient.rmse * 1e3, s.robot_vel.rmse * 1e3);
  o << line;
  std::snprintf(line, sizeof line,
                "  position rmse steady %.2f mm (n %llu) / accelerating %.2f mm (n %llu); orientation rmse steady %.2f "
                "mrad (n %llu) / turning %.2f mrad (n %llu)\n",
                s.robot_pos_steady.rmse * 1e3, static_cast<unsigned long long>(s.robot_pos_steady.n),
                s.robot_pos_maneuver.rmse * 1e3, static_cast<unsigned long long>(s.robot_pos_maneuver.n),
                s.robot_orient_steady.rmse * 1e3, static_cast<unsigned long long>(s.robot_orient_steady.n),
                s.robot_orient_turning.rmse * 1e3, static_cast<unsigned long long>(s.robot_orient_turning.n));
  o << line;
  o << "  id swaps " << s.id_swaps << " (" << s.swap_frames << " frames), ghost robot frames " << s.ghost_robots
    << "\n\n";
  std::snprintf(line, sizeof line,
                "kicks: %llu true (>= min speed), %llu detected, recall %.1f %%, delay median %.2f / p95 %.2f camera "
                "frames, false kicks %llu; unreadable (scenario ended, < 2 detections) %llu\n",
                static_cast<unsigned long long>(s.kicks_counted), static_cast<unsigned long long>(s.kicks_detected),
                100 * s.kick_recall, s.kick_delay_median, s.kick_delay_p95,
                static_cast<unsigned long long>(s.false_kicks), static_cast<unsigned long long>(s.kicks_unreadable));
  o << line;
  std::snprintf(line, sizeof line,
                "  by class: kicker kicks %llu/%llu (recall %.1f %%, delay median %.2f), robot collisions %llu/%llu "
                "(recall %.1f %%, delay median %.2f)\n",
                static_cast<unsigned long long>(s.kicker_detected), static_cast<unsigned long long>(s.kicker_counted),
                100 * s.kicker_recall, s.kicker_delay_median, static_cast<unsigned long long>(s.collision_detected),
                static_cast<unsigned long long>(s.collision_counted), 100 * s.collision_recall,
                s.collision_delay_median);
  o << line;
  std::snprintf(line, sizeof line, "  deflections off robots (not kicks; matched, not false): %llu/%llu detected\n",
                static_cast<unsigned long long>(s.deflection_detected),
                static_cast<unsigned long long>(s.deflection_counted));
  o << line;
  std::snprintf(line, sizeof line,
                "chips: %llu/%llu classified chip in time (%llu more left out: the truth ends before the read "
                "time); flat kicks called chip: %llu/%llu\n",
                static_cast<unsigned long long>(s.chips_correct), static_cast<unsigned long long>(s.chips_counted),
                static_cast<unsigned long long>(s.chips_unreadable),
                static_cast<unsigned long long>(s.flats_called_chip), static_cast<unsigned long long>(s.flats_counted));
  o << line;
  return o.str();
}

std::string score_json(const VisionScore& s) {
  using nlohmann::json;
  auto err = [](const ErrorStats& e) {
    return json{{"n", e.n},     {"rmse", e.rmse}, {"median", e.median},          {"p95", e.p95},
                {"max", e.max}, {"t_max", e.t_max}, {"catastrophic", e.catastrophic}};
  };
  json j;
  j["outputs"] = s.outputs;
  j["truth_samples"] = s.truth_samples;
  j["non_finite"] = s.nan_values;
  for (const auto& [name, e] : s.ball) j["ball"][name] = err(e);
  j["missing_ball"] = s.missing_ball;
  j["teleport_excluded"] = s.teleport_excluded;
  j["robot"] = {{"position", err(s.robot_pos)},      {"orientation", err(s.robot_orient)},
                {"velocity", err(s.robot_vel)},      {"id_swaps", s.id_swaps},
                {"swap_frames", s.swap_frames},      {"ghost_frames", s.ghost_robots},
                {"position_steady", err(s.robot_pos_steady)}, {"position_accelerating", err(s.robot_pos_maneuver)},
                {"orientation_steady", err(s.robot_orient_steady)}, {"orientation_turning", err(s.robot_orient_turning)}};
  j["kicks"] = {{"counted", s.kicks_counted},         {"detected", s.kicks_detected},
                {"recall", s.kick_recall},            {"delay_median_frames", s.kick_delay_median},
                {"delay_p95_frames", s.kick_delay_p95}, {"false", s.false_kicks},
                {"chips_counted", s.chips_counted},   {"chips_correct", s.chips_correct},
                {"flats_counted", s.flats_counted},   {"flats_called_chip", s.flats_called_chip},
                {"chips_unreadable", s.chips_unreadable},
                {"kicks_unreadable", s.kicks_unreadable}};
  j["kicks"]["kicker"] = {{"counted", s.kicker_counted}, {"detected", s.kicker_detected},
                          {"recall", s.kicker_recall}, {"delay_median_frames", s.kicker_delay_median}};
  j["kicks"]["collision"] = {{"counted", s.collision_counted}, {"detected", s.collision_detected},
                             {"recall", s.collision_recall}, {"delay_median_frames", s.collision_delay_median}};
  j["kicks"]["deflection"] = {{"counted", s.deflection_counted}, {"detected", s.deflection_detected}};
  json fl = json::array();
  for (const auto& f : s.false_kick_list)
    fl.push_back({{"t_start", f.t_start}, {"t_first", f.t_first}, {"robot_dist", f.robot_dist}, {"max_dv", f.max_dv},
                  {"speed_before", f.speed_before}, {"speed_after", f.speed_after}});
  j["false_kick_list"] = fl;
  json list = json::array();
  for (const auto& k : s.kicks) {
    json x{{"t", k.t_true},         {"speed", k.speed}, {"chip", k.chip},       {"apex", k.apex},
           {"class", k.deflection ? "deflection" : k.collision ? "collision" : "kicker"}, {"robot", k.robot},
           {"detected", k.detected}, {"ever_chip", k.ever_chip}};
    if (k.detected) x["delay_frames"] = k.delay_frames;
    if (k.chip_at_frames) x["chip_at_frames"] = *k.chip_at_frames;
    list.push_back(x);
  }
  j["kick_list"] = list;
  return j.dump(2) + "\n";
}

}  // namespace sslkit::vision
