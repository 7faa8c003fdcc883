// Tracked vision (PROTOCOLS.md §2), bytes built by hand. Units are metres.
// Floats: 1.0f = 00 00 80 3f, 2.0f = 00 00 00 40, 0.5f = 00 00 00 3f, -1.5f = 00 00 c0 bf,
// 0.25f = 00 00 80 3e, 4.0f = 00 00 80 40, 3.0f = 00 00 40 40, -3.0f = 00 00 40 c0.
#include "proto/roundtrip.hpp"
#include "ssl_vision_wrapper_tracked.pb.h"

namespace sslkit {
namespace {
using test::decode_exact;

TEST(ProtoFixture, TrackerWrapperWithKickedBallAndCapabilities) {
  auto w = decode_exact<TrackerWrapperPacket>(
      "0a 02 75 31"                   // 1 uuid = "u1"
      "12 01 54"                      // 2 source_name = "T"
      "1a aa 01"                      // 3 tracked_frame, 170 bytes
      "  08 09"                       //   1 frame_number = 9
      "  11 00 00 00 00 00 00 f8 3f"  //   2 timestamp = 1.5 s
      "  1a 27"                       //   3 balls[0], 39 bytes
      "    0a 0f 0d 00 00 80 3f 15 00 00 00 40 1d 00 00 00 3f"  // 1 pos = (1, 2, 0.5) m
      "    12 0f 0d 00 00 c0 bf 15 00 00 80 3e 1d 00 00 80 40"  // 2 vel = (-1.5, 0.25, 4) m/s
      "    1d 00 00 80 3f"            //     3 visibility = 1
      "  22 2d"                       //   4 robots[0], 45 bytes
      "    0a 04 08 03 10 02"         //     1 robot_id = {id 3, team BLUE}
      "    12 0a 0d 00 00 80 3f 15 00 00 00 40"  // 2 pos = (1, 2) m
      "    1d 00 00 00 3f"            //     3 orientation = 0.5 rad
      "    22 0a 0d 00 00 80 3e 15 00 00 c0 bf"  // 4 vel = (0.25, -1.5) m/s
      "    2d 00 00 00 40"            //     5 vel_angular = 2 rad/s
      "    35 00 00 00 3f"            //     6 visibility = 0.5
      "  2a 41"                       //   5 kicked_ball, 65 bytes
      "    0a 0a 0d 00 00 80 3f 15 00 00 00 40"  // 1 pos = (1, 2) m
      "    12 0f 0d 00 00 80 40 15 00 00 00 3f 1d 00 00 00 40"  // 2 vel = (4, 0.5, 2) m/s
      "    19 00 00 00 00 00 00 f0 3f"  //   3 start_timestamp = 1.0 s
      "    21 00 00 00 00 00 00 00 40"  //   4 stop_timestamp = 2.0 s
      "    2a 0a 0d 00 00 40 40 15 00 00 40 c0"  // 5 stop_pos = (3, -3) m
      "    32 04 08 03 10 02"         //     6 robot_id = {id 3, team BLUE}
      "  30 01 30 03");               //   6 capabilities = [DETECT_FLYING_BALLS, DETECT_KICKED_BALLS] (unpacked)
  EXPECT_EQ(w.uuid(), "u1");
  EXPECT_EQ(w.source_name(), "T");
  const auto& f = w.tracked_frame();
  EXPECT_EQ(f.frame_number(), 9u);
  EXPECT_EQ(f.timestamp(), 1.5);
  ASSERT_EQ(f.balls_size(), 1);
  EXPECT_EQ(f.balls(0).pos().z(), 0.5f);
  EXPECT_EQ(f.balls(0).vel().x(), -1.5f);
  ASSERT_EQ(f.robots_size(), 1);
  EXPECT_EQ(f.robots(0).robot_id().id(), 3u);
  EXPECT_EQ(f.robots(0).robot_id().team(), BLUE);
  EXPECT_EQ(f.robots(0).vel_angular(), 2.0f);
  const auto& k = f.kicked_ball();
  EXPECT_EQ(k.vel().z(), 2.0f);
  EXPECT_EQ(k.stop_timestamp(), 2.0);
  EXPECT_EQ(k.stop_pos().y(), -3.0f);
  EXPECT_EQ(k.robot_id().id(), 3u);
  ASSERT_EQ(f.capabilities_size(), 2);
  EXPECT_EQ(f.capabilities(0), CAPABILITY_DETECT_FLYING_BALLS);
  EXPECT_EQ(f.capabilities(1), CAPABILITY_DETECT_KICKED_BALLS);
}

TEST(ProtoFixture, TrackerWrapperRequiresUuid) {
  TrackerWrapperPacket w;
  EXPECT_FALSE(w.ParseFromString(test::unhex("12 01 54"))) << "uuid is required";
}

}  // namespace
}  // namespace sslkit
