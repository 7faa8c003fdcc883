#include "vision/world_builder.hpp"

#include <cmath>
#include <cstdio>

#include "core/rng.hpp"
#include "ssl_vision_wrapper_tracked.pb.h"
#include "sslkit.pb.h"

namespace sslkit::vision {
namespace {

float fin(double v) { return std::isfinite(v) ? static_cast<float>(v) : 0.0f; }
double find(double v) { return std::isfinite(v) ? v : 0.0; }

::Team team_of(TeamColor c) { return c == TeamColor::kBlue ? ::BLUE : ::YELLOW; }

template <class V3>
void set3(V3* v, const Vec3& p) {
  v->set_x(fin(p.x()));
  v->set_y(fin(p.y()));
  v->set_z(fin(p.z()));
}
template <class V2>
void set2(V2* v, const Vec2& p) {
  v->set_x(fin(p.x()));
  v->set_y(fin(p.y()));
}

bool has_ball(const FusedRobot& r, const BallOutput& b, const WorldBuilderOptions& o, double robot_radius) {
  if (b.balls.empty()) return false;
  const FusedBall& ball = b.balls.front();
  if (ball.attached) return ball.robot_team == r.team && ball.robot_id == r.id;
  if (ball.airborne) return false;
  const Vec2 front = r.state.pos + (robot_radius + 0.0215) * unit(r.state.orientation);
  return (ball.pos.head<2>() - front).norm() < o.dribbler_reach;
}

}  // namespace

void build_world_state(const Snapshot& s, const std::optional<Field>& field, const BallParams& model,
                       const WorldBuilderOptions& o, WorldState* w) {
  w->Clear();
  w->set_frame_number(s.frame);
  w->set_t(find(s.t));
  w->set_t_capture_latest(find(s.t_capture_latest));
  for (const auto& b : s.ball.balls) {
    BallState* bs = w->add_balls();
    set3(bs->mutable_pos(), b.pos);
    set3(bs->mutable_vel(), b.vel);
    bs->set_visibility(fin(b.visibility));
    bs->set_airborne(b.airborne);
    if (b.attached) {
      bs->mutable_controlled_by()->set_id(b.robot_id);
      bs->mutable_controlled_by()->set_team(team_of(b.robot_team));
    }
    bs->set_last_seen(fin(std::max(0.0, s.t - b.last_seen)));
  }
  const double rr = field ? field->max_robot_radius : 0.09;
  for (const auto& r : s.robots) {
    RobotState* rs = w->add_robots();
    rs->mutable_id()->set_id(r.id);
    rs->mutable_id()->set_team(team_of(r.team));
    set2(rs->mutable_pos(), r.state.pos);
    rs->set_orientation(fin(wrap_angle(r.state.orientation)));
    set2(rs->mutable_vel(), r.state.vel);
    rs->set_vel_angular(fin(r.state.omega));
    rs->set_visibility(fin(r.visibility));
    rs->set_has_ball(has_ball(r, s.ball, o, rr));
  }
  if (s.ball.kick) {
    const KickInfo& k = *s.ball.kick;
    Kick* kk = w->mutable_kick();
    kk->mutable_kicker()->set_id(k.event.robot_id);
    kk->mutable_kicker()->set_team(team_of(k.event.team));
    kk->set_t_start(find(k.t_start));
    set2(kk->mutable_pos(), k.pos);
    set3(kk->mutable_vel(), k.vel);
    kk->set_chip(k.chip);
    kk->set_t_stop(find(k.t_stop));
    set2(kk->mutable_stop_pos(), k.stop_pos);
    // Confidence from the fit quality: 1 at noise level, 0 at 10 cm rms.
    kk->set_confidence(fin(std::clamp(1.0 - k.rms / 0.1, 0.0, 1.0)));
  }
  if (field && o.include_field) field->to_info(w->mutable_field());
  model.to_proto(w->mutable_ball_model());
  for (auto c : s.cameras) w->add_cameras(c);
}

void build_tracker_packet(const Snapshot& s, const std::string& uuid, const std::string& source_name,
                          TrackerWrapperPacket* p) {
  p->Clear();
  p->set_uuid(uuid);
  p->set_source_name(source_name);
  TrackedFrame* f = p->mutable_tracked_frame();
  f->set_frame_number(static_cast<std::uint32_t>(s.frame));
  f->set_timestamp(find(s.t));
  for (const auto& b : s.ball.balls) {
    TrackedBall* tb = f->add_balls();
    set3(tb->mutable_pos(), b.pos);
    set3(tb->mutable_vel(), b.vel);
    tb->set_visibility(fin(b.visibility));
  }
  for (const auto& r : s.robots) {
    TrackedRobot* tr = f->add_robots();
    tr->mutable_robot_id()->set_id(r.id);
    tr->mutable_robot_id()->set_team(team_of(r.team));
    set2(tr->mutable_pos(), r.state.pos);
    tr->set_orientation(fin(wrap_angle(r.state.orientation)));
    set2(tr->mutable_vel(), r.state.vel);
    tr->set_vel_angular(fin(r.state.omega));
    tr->set_visibility(fin(r.visibility));
  }
  if (s.ball.kick) {
    const KickInfo& k = *s.ball.kick;
    KickedBall* kb = f->mutable_kicked_ball();
    set2(kb->mutable_pos(), k.pos);
    set3(kb->mutable_vel(), k.vel);
    kb->set_start_timestamp(find(k.t_start));
    kb->set_stop_timestamp(find(k.t_stop));
    set2(kb->mutable_stop_pos(), k.stop_pos);
    kb->mutable_robot_id()->set_id(k.event.robot_id);
    kb->mutable_robot_id()->set_team(team_of(k.event.team));
  }
  f->add_capabilities(CAPABILITY_DETECT_FLYING_BALLS);
  f->add_capabilities(CAPABILITY_DETECT_MULTIPLE_BALLS);
  f->add_capabilities(CAPABILITY_DETECT_KICKED_BALLS);
}

std::string make_uuid(std::uint64_t seed) {
  Rng rng(seed);
  const std::uint64_t a = rng.next(), b = rng.next();
  unsigned char x[16];
  for (int i = 0; i < 8; ++i) x[i] = static_cast<unsigned char>(a >> (8 * i));
  for (int i = 0; i < 8; ++i) x[8 + i] = static_cast<unsigned char>(b >> (8 * i));
  x[6] = static_cast<unsigned char>((x[6] & 0x0f) | 0x40);
  x[8] = static_cast<unsigned char>((x[8] & 0x3f) | 0x80);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%02x%02x%02x%02x-%02x%02x-%02x%02x-%02x%02x-%02x%02x%02x%02x%02x%02x", x[0], x[1],
                x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9], x[10], x[11], x[12], x[13], x[14], x[15]);
  return buf;
}

}  // namespace sslkit::vision
