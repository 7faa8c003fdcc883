#pragma once
// One envelope of every payload kind, with awkward values (negative times,
// NaN-free floats that are not exactly representable, packed repeated fields,
// bytes that are not UTF-8), for round-trip tests and fuzz seeds.
#include <string>
#include <vector>

#include "sslkit.pb.h"

namespace sslkit::test {

inline std::vector<Envelope> sample_envelopes() {
  std::vector<Envelope> out;
  auto base = [&](std::int64_t t, const char* src) {
    Envelope e;
    e.set_t_ns(t);
    e.set_source(src);
    e.set_seq(static_cast<std::uint64_t>(out.size()));
    return e;
  };
  {
    Envelope e = base(1700000000123456789LL, "udp://224.5.23.2:10006");
    auto* d = e.mutable_vision()->mutable_detection();
    d->set_frame_number(4711);
    d->set_t_capture(1700000000.1234567);
    d->set_t_sent(1700000000.13);
    d->set_camera_id(2);
    auto* b = d->add_balls();
    b->set_confidence(0.93f);
    b->set_x(-1234.5f);
    b->set_y(17.25f);
    b->set_pixel_x(321.0f);
    b->set_pixel_y(123.0f);
    auto* r = d->add_robots_blue();
    r->set_confidence(1.0f);
    r->set_robot_id(3);
    r->set_x(1.0e-3f);
    r->set_y(-4500.0f);
    r->set_orientation(-3.14159f);
    r->set_pixel_x(0);
    r->set_pixel_y(0);
    r->set_height(150.0f);
    e.mutable_vision()->set_source(SSL_SOURCE_SSL_VISION);
    out.push_back(e);
  }
  {
    Envelope e = base(1700000000200000000LL, "udp://224.5.23.2:10006");
    auto* g = e.mutable_vision()->mutable_geometry();
    auto* f = g->mutable_field();
    f->set_field_length(12000);
    f->set_field_width(9000);
    f->set_goal_width(1800);
    f->set_goal_depth(180);
    f->set_boundary_width(300);
    f->set_boundary_width_goal_line(600);
    f->set_goal_substitution_area_width(1000);
    f->set_ball_radius(21.5f);
    auto* l = f->add_field_lines();
    l->set_name("TopTouchLine");
    l->mutable_p1()->set_x(-6000);
    l->mutable_p1()->set_y(4500);
    l->mutable_p2()->set_x(6000);
    l->mutable_p2()->set_y(4500);
    l->set_thickness(10);
    l->set_type(TopTouchLine);
    auto* c = g->add_calib();
    c->set_camera_id(0);
    c->set_focal_length(390.5f);
    c->set_principal_point_x(300);
    c->set_principal_point_y(300);
    c->set_distortion(0.2f);
    c->set_q0(0.7f);
    c->set_q1(-0.7f);
    c->set_q2(0);
    c->set_q3(0);
    c->set_tx(0);
    c->set_ty(1250);
    c->set_tz(3500);
    auto* m = g->mutable_models();
    m->mutable_straight_two_phase()->set_acc_slide(-3.0);
    m->mutable_straight_two_phase()->set_acc_roll(-0.4);
    m->mutable_straight_two_phase()->set_k_switch(0.7);
    out.push_back(e);
  }
  {
    Envelope e = base(1700000000300000000LL, "udp://224.5.23.1:10003");
    auto* r = e.mutable_referee();
    r->set_packet_timestamp(1700000000300000ULL);
    r->set_stage(Referee::NORMAL_SECOND_HALF);
    r->set_stage_time_left(-1500000);  // overtime: negative, zigzag on the wire
    r->set_command(Referee::DIRECT_FREE_YELLOW);
    r->set_command_counter(42);
    r->set_command_timestamp(1700000000250000ULL);
    for (auto* t : {r->mutable_yellow(), r->mutable_blue()}) {
      t->set_name(t == r->mutable_yellow() ? "Yellow Team" : "Blue \xc3\xa9quipe");
      t->set_score(1);
      t->set_red_cards(0);
      t->set_yellow_cards(2);
      t->add_yellow_card_times(12000000);
      t->add_yellow_card_times(95000000);
      t->set_timeouts(4);
      t->set_timeout_time(300000000);
      t->set_goalkeeper(0);
    }
    r->mutable_designated_position()->set_x(-2500.5f);
    r->mutable_designated_position()->set_y(1000.0f);
    r->set_next_command(Referee::NORMAL_START);
    r->set_current_action_time_remaining(-20000);
    auto* ev = r->add_game_events();
    ev->set_type(GameEvent::BOUNDARY_CROSSING);  // type 41, oneof field 43
    ev->mutable_boundary_crossing()->set_by_team(BLUE);
    ev->mutable_boundary_crossing()->mutable_location()->set_x(4.5f);
    ev->mutable_boundary_crossing()->mutable_location()->set_y(-3.0f);
    r->set_match_type(ELIMINATION_PHASE);
    out.push_back(e);
  }
  {
    Envelope e = base(1700000000400000000LL, "udp://224.5.23.2:10010");
    auto* w = e.mutable_tracked();
    w->set_uuid("5f2c7a9e-0000-4000-8000-000000000001");
    w->set_source_name("TIGERs");
    auto* f = w->mutable_tracked_frame();
    f->set_frame_number(99);
    f->set_timestamp(1700000000.4);
    auto* b = f->add_balls();
    b->mutable_pos()->set_x(0.1f);
    b->mutable_pos()->set_y(-0.2f);
    b->mutable_pos()->set_z(0.0f);
    auto* k = f->mutable_kicked_ball();
    k->mutable_pos()->set_x(1);
    k->mutable_pos()->set_y(2);
    k->mutable_vel()->set_x(3);
    k->mutable_vel()->set_y(0);
    k->mutable_vel()->set_z(1.5f);
    k->set_start_timestamp(1700000000.35);
    f->add_capabilities(CAPABILITY_DETECT_KICKED_BALLS);
    out.push_back(e);
  }
  {
    Envelope e = base(1700000000500000000LL, "ssl-vision-fuse");
    auto* w = e.mutable_world();
    w->set_frame_number(7);
    w->set_t(1700000000.5);
    auto* b = w->add_balls();
    b->mutable_pos()->set_x(1.25f);
    b->mutable_pos()->set_y(-0.5f);
    b->mutable_pos()->set_z(0.0f);
    auto* r = w->add_robots();
    r->mutable_id()->set_id(1);
    r->mutable_id()->set_team(YELLOW);
    r->mutable_pos()->set_x(-1.0f);
    r->mutable_pos()->set_y(0.333333f);
    r->set_orientation(3.14159265f);
    w->mutable_field()->set_length(12.0f);
    w->mutable_field()->set_preset("div-a");
    w->add_cameras(0);
    w->add_cameras(3);
    out.push_back(e);
  }
  {
    Envelope e = base(1700000000600000000LL, "ssl-plan-freekick");
    auto* p = e.mutable_plan();
    p->set_team(BLUE);
    p->set_routine("pass-and-shoot");
    p->add_branch("Pass(3)");
    p->add_branch("kickTo(0.42,4.5,flat)");
    p->set_expected_value(0.31f);
    auto* o = p->add_outcomes();
    o->set_name("goal");
    o->set_probability(0.31f);
    p->set_rollouts(123456789012ULL);
    out.push_back(e);
  }
  {
    Envelope e = base(1700000000700000000LL, "ssl-plan-freekick");
    auto* c = e.mutable_commands();
    c->set_team(BLUE);
    auto* rc = c->add_commands();
    rc->set_id(3);
    rc->set_vel_forward(1.5f);
    rc->set_vel_left(-0.25f);
    rc->set_vel_angular(0.1f);
    rc->set_kick(KICK_CHIP);
    rc->set_kick_speed(4.0f);
    rc->set_kick_on_ball(false);  // differs from the default: must survive
    out.push_back(e);
  }
  {
    Envelope e = base(1700000000800000000LL, "serial:/dev/ttyACM0");
    auto* f = e.mutable_feedback()->add_feedback();
    f->set_id(3);
    f->set_team(BLUE);
    f->set_battery(15.9f);
    f->set_ball_in_barrier(true);
    f->add_wheel_speeds(1.0f);
    f->add_wheel_speeds(-1.0f);
    out.push_back(e);
  }
  {
    Envelope e = base(1700000000900000000LL, "udp://224.5.23.2:10005");
    auto* d = e.mutable_vision_legacy()->mutable_detection();
    d->set_frame_number(1);
    d->set_t_capture(1.5);
    d->set_t_sent(1.6);
    d->set_camera_id(0);
    out.push_back(e);
  }
  {
    Envelope e = base(1700000001000000000LL, "sim");
    e.mutable_truth()->set_t(1700000001.0);
    out.push_back(e);
  }
  {
    Envelope e = base(-5, "log:old.log");  // negative time: int64 survives both encodings
    e.mutable_raw()->set_log_type(5);
    e.mutable_raw()->set_data(std::string("\x00\xff\xfe binary \x80", 13));
    out.push_back(e);
  }
  {
    Envelope e;  // empty: no fields at all
    out.push_back(e);
  }
  return out;
}

}  // namespace sslkit::test
