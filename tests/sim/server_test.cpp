// The live simulator on loopback: a command sent to it moves the robot in the vision
// it sends back. Non-default ports (from the pid) so parallel tests do not clash.
#include "sim/server.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <thread>

#include "grSim_Packet.pb.h"
#include "io/endpoint.hpp"
#include "io/udp.hpp"
#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"
#include "ssl_vision_wrapper.pb.h"

namespace sslkit::sim {

namespace {

int base_port(int salt) { return 20000 + static_cast<int>((::getpid() * 7 + salt * 101) % 20000); }
std::string udp(int port) { return "udp://127.0.0.1:" + std::to_string(port); }

ServerOptions options(int p) {
  ServerOptions o;
  o.vision = udp(p);
  o.referee = "";
  o.grsim = udp(p + 1);
  o.control = udp(p + 2);
  o.blue = udp(p + 3);
  o.yellow = udp(p + 4);
  o.status_port_blue = static_cast<std::uint16_t>(p + 5);
  o.status_port_yellow = static_cast<std::uint16_t>(p + 6);
  o.rules = "div-b";
  o.robots_per_team = 2;
  o.camera.count = 4;
  o.camera.miss_robot = 0;
  o.speed = 2.0;
  o.duration = 6.0;
  return o;
}

// Latest x [m] of blue robot `id` seen in the vision stream within `seconds` of wall time.
bool last_blue_x(UdpReceiver& in, std::uint32_t id, double seconds, double* x) {
  std::string data;
  bool seen = false;
  auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (!in.receive(data, 20)) continue;
    SSL_WrapperPacket p;
    if (!p.ParseFromString(data) || !p.has_detection()) continue;
    for (const auto& r : p.detection().robots_blue())
      if (r.robot_id() == id) {
        *x = static_cast<double>(r.x()) / 1000.0;
        seen = true;
      }
  }
  return seen;
}

}  // namespace

TEST(SimServer, GrsimCommandMovesTheRobotInTheVision) {
  int p = base_port(1);
  ServerOptions o = options(p);
  UdpReceiver vision(parse_endpoint(o.vision));
  UdpReceiver status(parse_endpoint(udp(p + 5)));
  Server server(o);
  std::thread t([&] { server.run(); });
  double x0 = 0, x1 = 0;
  ASSERT_TRUE(last_blue_x(vision, 0, 0.5, &x0));
  grSim_Packet pkt;
  auto* c = pkt.mutable_commands();
  c->set_timestamp(0);
  c->set_isteamyellow(false);
  auto* rc = c->add_robot_commands();
  rc->set_id(0);
  rc->set_kickspeedx(0);
  rc->set_kickspeedz(0);
  rc->set_veltangent(1.0f);  // blue 0 faces +x: forward is +x
  rc->set_velnormal(0);
  rc->set_velangular(0);
  rc->set_spinner(false);
  rc->set_wheelsspeed(false);
  UdpSender to(parse_endpoint(o.grsim));
  // The sender's port gets Robots_Status; we listen on p + 5 at the sender's address (loopback).
  ASSERT_TRUE(to.send(pkt.SerializeAsString()));
  ASSERT_TRUE(last_blue_x(vision, 0, 0.8, &x1));  // ~1.6 s simulated at --speed 2
  EXPECT_GT(x1 - x0, 0.5);
  std::string st;
  EXPECT_TRUE(status.receive(st, 500));
  server.stop();
  t.join();
  EXPECT_GT(server.stats().grsim_packets, 0u);
  EXPECT_GT(server.stats().vision_sent, 100u);
}

TEST(SimServer, SimulationProtocolTeleportAndRobotControlWithFeedback) {
  int p = base_port(2);
  ServerOptions o = options(p);
  UdpReceiver vision(parse_endpoint(o.vision));
  Server server(o);
  std::thread t([&] { server.run(); });
  // Teleport blue 1 to (1, 1) facing +y, then drive it with a global velocity.
  SimulatorCommand cmd;
  auto* tr = cmd.mutable_control()->add_teleport_robot();
  tr->mutable_id()->set_id(1);
  tr->mutable_id()->set_team(BLUE);
  tr->set_x(1.0f);
  tr->set_y(1.0f);
  tr->set_orientation(1.57f);
  UdpSender ctl(parse_endpoint(o.control));
  ASSERT_TRUE(ctl.send(cmd.SerializeAsString()));
  // The response comes back to the sender's port: listen there.
  RobotControl rc;
  auto* r = rc.add_robot_commands();
  r->set_id(1);
  r->mutable_move_command()->mutable_global_velocity()->set_x(-1.0f);
  r->mutable_move_command()->mutable_global_velocity()->set_y(0);
  r->mutable_move_command()->mutable_global_velocity()->set_angular(0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  UdpReceiver replies(parse_endpoint("udp://127.0.0.1:0"));
  // Send from the receiver's socket so the response reaches it.
  sockaddr_in to = parse_endpoint(o.blue).sockaddr();
  ASSERT_GT(::sendto(replies.fd(), rc.SerializeAsString().data(), rc.ByteSizeLong(), 0,
                     reinterpret_cast<const sockaddr*>(&to), sizeof to), 0);
  std::string data;
  ASSERT_TRUE(replies.receive(data, 1000));
  RobotControlResponse resp;
  ASSERT_TRUE(resp.ParseFromString(data));
  EXPECT_EQ(resp.errors_size(), 0);
  EXPECT_EQ(resp.feedback_size(), 2);
  double x = 0;
  ASSERT_TRUE(last_blue_x(vision, 1, 0.8, &x));
  EXPECT_LT(x, 0.6);  // started at 1.0, moving to -x at up to 1 m/s for ~1.6 s simulated
  EXPECT_GT(x, -1.5);
  server.stop();
  t.join();
  EXPECT_EQ(server.stats().control_packets, 1u);
  EXPECT_EQ(server.stats().robot_control_packets, 1u);
}

}  // namespace sslkit::sim
