#include "vision/ball_prediction.hpp"

#include <algorithm>

#include "sslkit.pb.h"

namespace sslkit::vision {

BallPrediction::BallPrediction(const FusedBall& b, const std::optional<KickInfo>& kick, double t_now,
                               const BallParams& m) {
  if (kick && t_now >= kick->t_start && t_now < kick->t_stop) {
    traj_ = kick->trajectory;
    offset_ = t_now - kick->t_start;
    return;
  }
  const bool up = b.airborne && (b.pos.z() > 1e-4 || b.vel.z() > 0);
  traj_ = BallTrajectory::from_state(up ? b.pos : Vec3(b.pos.x(), b.pos.y(), 0),
                                     up ? b.vel : Vec3(b.vel.x(), b.vel.y(), 0), m, /*sliding=*/false);
  offset_ = 0;
}

std::optional<BallPrediction> BallPrediction::from_world(const WorldState& w, const BallParams& m) {
  if (w.balls_size() == 0) return std::nullopt;
  const BallState& bs = w.balls(0);
  FusedBall b;
  b.pos = Vec3(bs.pos().x(), bs.pos().y(), bs.pos().z());
  b.vel = Vec3(bs.vel().x(), bs.vel().y(), bs.vel().z());
  b.airborne = bs.airborne();
  std::optional<KickInfo> k;
  if (w.has_kick()) {
    const Kick& kk = w.kick();
    KickInfo ki;
    ki.t_start = kk.t_start();
    ki.t_stop = kk.t_stop();
    ki.chip = kk.chip();
    const Vec2 p(kk.pos().x(), kk.pos().y());
    const Vec3 v(kk.vel().x(), kk.vel().y(), kk.vel().z());
    ki.trajectory = ki.chip && v.z() > 0 ? BallTrajectory(ChipBall(p, v, m))
                                         : BallTrajectory(FlatBall::kicked(p, v.head<2>(), m));
    k = ki;
  }
  return BallPrediction(b, k, w.t(), m);
}

BallKinematics BallPrediction::at(double dt) const { return traj_.state_at(offset_ + std::max(0.0, dt)); }

double BallPrediction::stop_time() const { return std::max(0.0, traj_.stop_time() - offset_); }

ChipBall::Windows BallPrediction::touchable_windows() const {
  ChipBall::Windows out;
  if (!traj_.is_chip()) {
    out.w[0] = {0.0, kInf};
    out.n = 1;
    return out;
  }
  const ChipBall::Windows w = traj_.chip().touchable_windows();
  for (int i = 0; i < w.n; ++i) {
    if (w.w[i].t1 <= offset_) continue;
    out.w[out.n++] = {std::max(0.0, w.w[i].t0 - offset_), w.w[i].t1 - offset_};
  }
  return out;
}

Vec2 robot_position_at(const Vec2& pos, const Vec2& vel, double dt, double max_dt) {
  return pos + vel * std::clamp(dt, 0.0, max_dt);
}

}  // namespace sslkit::vision
