// Simulation protocol (PROTOCOLS.md §5) and grSim's own protocol (§6), bytes built
// by hand. Floats: 1.0f = 00 00 80 3f, -1.5f = 00 00 c0 bf, 0.5f = 00 00 00 3f,
// 4.0f = 00 00 80 40, 10.0f = 00 00 20 41, 100.0f = 00 00 c8 42, 2.0f = 00 00 00 40,
// 0.25f = 00 00 80 3e, -3.0f = 00 00 40 c0. Doubles: 1.5 = .. f8 3f, 1.0 = .. f0 3f,
// -0.5 = .. e0 bf, 2.0 = .. 00 40, 0.5 = .. e0 3f, 90.0 = 00 00 00 00 00 80 56 40.
#include "grSim_Packet.pb.h"
#include "grSim_Robotstatus.pb.h"
#include "proto/roundtrip.hpp"
#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"

namespace sslkit {
namespace {
using test::decode_exact;

TEST(ProtoFixture, SimulationRobotControl) {
  auto c = decode_exact<RobotControl>(
      "0a 24"                         // 1 robot_commands[0], 36 bytes
      "  08 02"                       //   1 id = 2
      "  12 11 12 0f"                 //   2 move_command { 2 local_velocity, 15 bytes
      "    0d 00 00 80 3f 15 00 00 c0 bf 1d 00 00 00 3f"  // forward 1, left -1.5 m/s, angular 0.5 rad/s }
      "  1d 00 00 80 40"              //   3 kick_speed = 4 m/s
      "  25 00 00 20 41"              //   4 kick_angle = 10 deg
      "  2d 00 00 c8 42"              //   5 dribbler_speed = 100 rpm
      "0a 1a"                         // 1 robot_commands[1], 26 bytes
      "  08 05"                       //   1 id = 5
      "  12 16 0a 14"                 //   2 move_command { 1 wheel_velocity, 20 bytes
      "    0d 00 00 80 3f 15 00 00 00 40 1d 00 00 c0 bf 25 00 00 00 3f"  // FR 1, BR 2, BL -1.5, FL 0.5 m/s }
      "0a 15"                         // 1 robot_commands[2], 21 bytes
      "  08 01"                       //   1 id = 1
      "  12 11 1a 0f"                 //   2 move_command { 3 global_velocity, 15 bytes
      "    0d 00 00 80 3e 15 00 00 00 3f 1d 00 00 40 c0");  // x 0.25, y 0.5 m/s, angular -3 rad/s }
  ASSERT_EQ(c.robot_commands_size(), 3);
  const auto& a = c.robot_commands(0);
  EXPECT_EQ(a.id(), 2u);
  EXPECT_EQ(a.move_command().command_case(), RobotMoveCommand::kLocalVelocity);
  EXPECT_EQ(a.move_command().local_velocity().left(), -1.5f);
  EXPECT_EQ(a.kick_angle(), 10.0f);
  EXPECT_EQ(a.dribbler_speed(), 100.0f);
  EXPECT_EQ(c.robot_commands(1).move_command().wheel_velocity().back_left(), -1.5f);
  EXPECT_EQ(c.robot_commands(2).move_command().global_velocity().angular(), -3.0f);
  EXPECT_FALSE(c.robot_commands(1).has_kick_speed());
}

TEST(ProtoFixture, SimulationRobotControlResponse) {
  auto r = decode_exact<RobotControlResponse>(
      "0a 09 0a 02 45 31 12 03 62 61 64"  // 1 errors[0] = {code "E1", message "bad"}
      "12 04 08 03 10 01"             // 2 feedback[0] = {id 3, dribbler_ball_contact true}
      "12 02 08 04");                 // 2 feedback[1] = {id 4}
  ASSERT_EQ(r.errors_size(), 1);
  EXPECT_EQ(r.errors(0).code(), "E1");
  EXPECT_EQ(r.errors(0).message(), "bad");
  ASSERT_EQ(r.feedback_size(), 2);
  EXPECT_TRUE(r.feedback(0).dribbler_ball_contact());
  EXPECT_FALSE(r.feedback(1).has_dribbler_ball_contact());
}

TEST(ProtoFixture, SimulatorCommand) {
  auto s = decode_exact<SimulatorCommand>(
      "0a 31"                         // 1 control, 49 bytes
      "  0a 11"                       //   1 teleport_ball, 17 bytes
      "    0d 00 00 80 3f"            //     1 x = 1 m
      "    15 00 00 c0 bf"            //     2 y = -1.5 m
      "    25 00 00 00 40"            //     4 vx = 2 m/s
      "    40 01"                     //     8 roll = true
      "  12 17"                       //   2 teleport_robot[0], 23 bytes
      "    0a 04 08 03 10 01"         //     1 id = {id 3, team YELLOW}
      "    15 00 00 00 3f"            //     2 x = 0.5 m
      "    1d 00 00 80 3e"            //     3 y = 0.25 m
      "    25 00 00 00 40"            //     4 orientation = 2 rad
      "    40 01"                     //     8 present = true
      "  1d 00 00 80 3f"              //   3 simulation_speed = 1
      "12 2d"                         // 2 config, 45 bytes
      "  12 28"                       //   2 robot_specs[0], 40 bytes
      "    0a 04 08 01 10 02"         //     1 id = {id 1, team BLUE}
      "    15 00 00 80 3e"            //     2 radius = 0.25 m
      "    52 05 2d 00 00 80 40"      //     10 limits = {5 vel_absolute_max 4 m/s}
      "    6a 14 0d 00 00 80 3f 15 00 00 00 40 1d 00 00 c0 bf 25 00 00 00 3f"  // 13 wheel_angles
      "  20 a4 4e");                  //   4 vision_port = 10020
  const auto& b = s.control().teleport_ball();
  EXPECT_EQ(b.x(), 1.0f);
  EXPECT_FALSE(b.has_z());
  EXPECT_TRUE(b.roll());
  EXPECT_FALSE(b.teleport_safely());
  const auto& t = s.control().teleport_robot(0);
  EXPECT_EQ(t.id().id(), 3u);
  EXPECT_EQ(t.id().team(), YELLOW);
  EXPECT_TRUE(t.present());
  EXPECT_EQ(s.control().simulation_speed(), 1.0f);
  const auto& spec = s.config().robot_specs(0);
  EXPECT_EQ(spec.radius(), 0.25f);
  EXPECT_EQ(spec.height(), 0.15f) << "unset: the proto default 0.15 m";
  EXPECT_EQ(spec.limits().vel_absolute_max(), 4.0f);
  EXPECT_EQ(spec.wheel_angles().back_left(), -1.5f);
  EXPECT_EQ(s.config().vision_port(), 10020u);
}

TEST(ProtoFixture, GrsimPacketWithCommandsAndReplacement) {
  auto p = decode_exact<grSim_Packet>(
      "0a 2c"                         // 1 commands, 44 bytes
      "  09 00 00 00 00 00 00 f8 3f"  //   1 timestamp = 1.5
      "  10 01"                       //   2 isteamyellow = true
      "  1a 1f"                       //   3 robot_commands[0], 31 bytes
      "    08 02"                     //     1 id = 2
      "    15 00 00 80 40"            //     2 kickspeedx = 4 m/s
      "    1d 00 00 00 00"            //     3 kickspeedz = 0
      "    25 00 00 80 3f"            //     4 veltangent = 1 m/s
      "    2d 00 00 c0 bf"            //     5 velnormal = -1.5 m/s
      "    35 00 00 00 3f"            //     6 velangular = 0.5 rad/s
      "    38 01"                     //     7 spinner = true
      "    40 00"                     //     8 wheelsspeed = false
      "12 40"                         // 2 replacement, 64 bytes
      "  0a 1b"                       //   1 ball, 27 bytes
      "    09 00 00 00 00 00 00 f0 3f"  //   1 x = 1 m
      "    11 00 00 00 00 00 00 e0 bf"  //   2 y = -0.5 m
      "    19 00 00 00 00 00 00 00 40"  //   3 vx = 2 m/s
      "  12 21"                       //   2 robots[0], 33 bytes
      "    09 00 00 00 00 00 00 e0 3f"  //   1 x = 0.5 m
      "    11 00 00 00 00 00 00 f8 3f"  //   2 y = 1.5 m
      "    19 00 00 00 00 00 80 56 40"  //   3 dir = 90 degrees
      "    20 03"                     //     4 id = 3
      "    28 00"                     //     5 yellowteam = false
      "    30 00");                   //     6 turnon = false
  const auto& c = p.commands();
  EXPECT_EQ(c.timestamp(), 1.5);
  EXPECT_TRUE(c.isteamyellow());
  ASSERT_EQ(c.robot_commands_size(), 1);
  EXPECT_EQ(c.robot_commands(0).kickspeedx(), 4.0f);
  EXPECT_EQ(c.robot_commands(0).velnormal(), -1.5f);
  EXPECT_TRUE(c.robot_commands(0).spinner());
  EXPECT_FALSE(c.robot_commands(0).has_wheel1());
  const auto& r = p.replacement();
  EXPECT_EQ(r.ball().y(), -0.5);
  EXPECT_FALSE(r.ball().has_vy());
  EXPECT_EQ(r.robots(0).dir(), 90.0);
  EXPECT_TRUE(r.robots(0).has_turnon());
  EXPECT_FALSE(r.robots(0).turnon());
  grSim_RobotReplacement unset;
  EXPECT_TRUE(unset.turnon()) << "absent turnon means on, as grSim treats it";
}

TEST(ProtoFixture, GrsimRobotsStatus) {
  auto s = decode_exact<Robots_Status>(
      "0a 08 08 03 10 01 18 00 20 01"   // robots_status[0] = {robot_id 3, infrared, no flat, chip}
      "0a 08 08 00 10 00 18 00 20 00");  // robots_status[1] = {robot_id 0, all false}
  ASSERT_EQ(s.robots_status_size(), 2);
  EXPECT_EQ(s.robots_status(0).robot_id(), 3);
  EXPECT_TRUE(s.robots_status(0).infrared());
  EXPECT_TRUE(s.robots_status(0).chip_kick());
  EXPECT_FALSE(s.robots_status(1).infrared());
}

}  // namespace
}  // namespace sslkit
