// SSL-Vision wire format (PROTOCOLS.md §1), bytes built by hand from field numbers
// and wire types. Tag byte = field << 3 | wire type (0 varint, 1 fixed64, 2 length,
// 5 fixed32). Floats/doubles are little-endian IEEE 754:
//   1.0f = 00 00 80 3f   0.5f = 00 00 00 3f   -1.5f = 00 00 c0 bf   2.0f = 00 00 00 40
//   0.25f = 00 00 80 3e  100.0f = 00 00 c8 42 -250.0f = 00 00 7a c3 10.0f = 00 00 20 41
//   4.0f = 00 00 80 40   3.0f = 00 00 40 40   21.5f = 00 00 ac 41   90.0f = 00 00 b4 42
//   1.0 = 00 00 00 00 00 00 f0 3f   1.5 = .. f8 3f   2.0 = .. 00 40   0.5 = .. e0 3f
//   -3.0 = .. 08 c0   -0.5 = .. e0 bf   0.75 = .. e8 3f
#include "proto/roundtrip.hpp"
#include "ssl_vision_wrapper.pb.h"
#include "ssl_vision_wrapper_legacy.pb.h"

namespace sslkit {
namespace {
using test::decode_exact;

TEST(ProtoFixture, VisionWrapperWithDetection) {
  auto w = decode_exact<SSL_WrapperPacket>(
      "0a 61"                          // 1 detection, 97 bytes
      "  08 07"                        //   1 frame_number = 7
      "  11 00 00 00 00 00 00 f8 3f"   //   2 t_capture = 1.5 s
      "  19 00 00 00 00 00 00 00 40"   //   3 t_sent = 2.0 s
      "  20 01"                        //   4 camera_id = 1
      "  2a 19"                        //   5 balls[0], 25 bytes
      "    0d 00 00 80 3f"             //     1 confidence = 1.0
      "    1d 00 00 c8 42"             //     3 x = 100 mm
      "    25 00 00 7a c3"             //     4 y = -250 mm
      "    35 00 00 20 41"             //     6 pixel_x = 10
      "    3d 00 00 80 40"             //     7 pixel_y = 4
      "  3a 25"                        //   7 robots_blue[0], 37 bytes
      "    0d 00 00 00 3f"             //     1 confidence = 0.5
      "    10 03"                      //     2 robot_id = 3
      "    1d 00 00 c0 bf"             //     3 x = -1.5 mm
      "    25 00 00 00 40"             //     4 y = 2 mm
      "    2d 00 00 80 3e"             //     5 orientation = 0.25 rad
      "    35 00 00 80 3f"             //     6 pixel_x = 1
      "    3d 00 00 00 40"             //     7 pixel_y = 2
      "    45 00 00 b4 42"             //     8 height = 90 mm
      "  41 00 00 00 00 00 00 e0 3f"   //   8 t_capture_camera = 0.5 s
      "18 02");                        // 3 source = SSL_SOURCE_SSL_VISION
  ASSERT_TRUE(w.has_detection());
  const auto& d = w.detection();
  EXPECT_EQ(d.frame_number(), 7u);
  EXPECT_EQ(d.t_capture(), 1.5);
  EXPECT_EQ(d.t_sent(), 2.0);
  EXPECT_EQ(d.t_capture_camera(), 0.5);
  EXPECT_EQ(d.camera_id(), 1u);
  ASSERT_EQ(d.balls_size(), 1);
  EXPECT_EQ(d.balls(0).x(), 100.0f);
  EXPECT_EQ(d.balls(0).y(), -250.0f);
  EXPECT_FALSE(d.balls(0).has_z());
  EXPECT_EQ(d.robots_yellow_size(), 0);
  ASSERT_EQ(d.robots_blue_size(), 1);
  EXPECT_EQ(d.robots_blue(0).robot_id(), 3u);
  EXPECT_EQ(d.robots_blue(0).orientation(), 0.25f);
  EXPECT_EQ(d.robots_blue(0).height(), 90.0f);
  EXPECT_EQ(w.source(), SSL_SOURCE_SSL_VISION);
}

TEST(ProtoFixture, VisionGeometryWithCalibrationModelsAnd2026Fields) {
  auto w = decode_exact<SSL_WrapperPacket>(
      "12 83 02"                      // 2 geometry, 259 bytes (varint 83 02)
      "  0a 7d"                       //   1 field, 125 bytes
      "    08 e0 5d"                  //     1 field_length = 12000
      "    10 a8 46"                  //     2 field_width = 9000
      "    18 88 0e"                  //     3 goal_width = 1800
      "    20 b4 01"                  //     4 goal_depth = 180
      "    28 ac 02"                  //     5 boundary_width = 300
      "    32 22"                     //     6 field_lines[0], 34 bytes
      "      0a 01 4c"                //       1 name = "L"
      "      12 0a 0d 00 00 80 3f 15 00 00 00 40"  // 2 p1 = (1, 2)
      "      1a 0a 0d 00 00 c0 bf 15 00 00 00 3f"  // 3 p2 = (-1.5, 0.5)
      "      25 00 00 20 41"          //       4 thickness = 10
      "      28 06"                   //       5 type = HalfwayLine
      "    3a 25"                     //     7 field_arcs[0], 37 bytes
      "      0a 01 43"                //       1 name = "C"
      "      12 0a 0d 00 00 80 3f 15 00 00 00 40"  // 2 center = (1, 2)
      "      1d 00 00 80 40"          //       3 radius = 4
      "      25 00 00 80 3e"          //       4 a1 = 0.25 rad
      "      2d 00 00 00 40"          //       5 a2 = 2 rad
      "      35 00 00 20 41"          //       6 thickness = 10
      "      38 01"                   //       7 type = CenterCircle
      "    40 88 0e"                  //     8 penalty_area_depth = 1800
      "    48 90 1c"                  //     9 penalty_area_width = 3600
      "    50 f4 03"                  //     10 center_circle_radius = 500
      "    58 0a"                     //     11 line_thickness = 10
      "    60 c0 3e"                  //     12 goal_center_to_penalty_mark = 8000
      "    68 9b 01"                  //     13 goal_height = 155
      "    75 00 00 ac 41"            //     14 ball_radius = 21.5 (float)
      "    7d 00 00 b4 42"            //     15 max_robot_radius = 90 (float)
      "    80 01 d8 04"               //     16 boundary_width_goal_line = 600 (2026; tag 16 is 2 bytes)
      "    88 01 e8 07"               //     17 goal_substitution_area_width = 1000 (2026)
      "  12 46"                       //   2 calib[0], 70 bytes
      "    08 02"                     //     1 camera_id = 2
      "    15 00 00 c8 42"            //     2 focal_length = 100
      "    1d 00 00 20 41"            //     3 principal_point_x = 10
      "    25 00 00 80 40"            //     4 principal_point_y = 4
      "    2d 00 00 80 3e"            //     5 distortion = 0.25
      "    35 00 00 80 3f"            //     6 q0 = 1
      "    3d 00 00 00 3f"            //     7 q1 = 0.5
      "    45 00 00 c0 bf"            //     8 q2 = -1.5
      "    4d 00 00 00 40"            //     9 q3 = 2
      "    55 00 00 c8 42"            //     10 tx = 100
      "    5d 00 00 7a c3"            //     11 ty = -250
      "    65 00 00 40 40"            //     12 tz = 3
      "    6d 00 00 80 3f"            //     13 derived_camera_world_tx = 1
      "    80 01 8c 06"               //     16 pixel_image_width = 780
      "    88 01 c4 04"               //     17 pixel_image_height = 580
      "  1a 3a"                       //   3 models, 58 bytes
      "    0a 1b"                     //     1 straight_two_phase, 27 bytes
      "      09 00 00 00 00 00 00 08 c0"  //   1 acc_slide = -3 m/s^2
      "      11 00 00 00 00 00 00 e0 bf"  //   2 acc_roll = -0.5 m/s^2
      "      19 00 00 00 00 00 00 e8 3f"  //   3 k_switch = 0.75
      "    12 1b"                     //     2 chip_fixed_loss, 27 bytes
      "      09 00 00 00 00 00 00 e0 3f"  //   1 damping_xy_first_hop = 0.5
      "      11 00 00 00 00 00 00 e8 3f"  //   2 damping_xy_other_hops = 0.75
      "      19 00 00 00 00 00 00 f0 3f"  //   3 damping_z = 1
      "18 04");                       // 3 source = SSL_SOURCE_GRSIM
  ASSERT_TRUE(w.has_geometry());
  const auto& f = w.geometry().field();
  EXPECT_EQ(f.field_length(), 12000);
  EXPECT_EQ(f.field_width(), 9000);
  EXPECT_EQ(f.penalty_area_width(), 3600);
  EXPECT_EQ(f.goal_center_to_penalty_mark(), 8000);
  EXPECT_EQ(f.ball_radius(), 21.5f);
  EXPECT_EQ(f.boundary_width_goal_line(), 600);
  EXPECT_EQ(f.goal_substitution_area_width(), 1000);
  ASSERT_EQ(f.field_lines_size(), 1);
  EXPECT_EQ(f.field_lines(0).type(), HalfwayLine);
  EXPECT_EQ(f.field_lines(0).p2().x(), -1.5f);
  ASSERT_EQ(f.field_arcs_size(), 1);
  EXPECT_EQ(f.field_arcs(0).a2(), 2.0f);
  ASSERT_EQ(w.geometry().calib_size(), 1);
  const auto& c = w.geometry().calib(0);
  EXPECT_EQ(c.camera_id(), 2u);
  EXPECT_EQ(c.ty(), -250.0f);
  EXPECT_EQ(c.pixel_image_height(), 580u);
  EXPECT_FALSE(c.has_derived_camera_world_ty());
  EXPECT_EQ(w.geometry().models().straight_two_phase().acc_slide(), -3.0);
  EXPECT_EQ(w.geometry().models().chip_fixed_loss().damping_z(), 1.0);
  EXPECT_EQ(w.source(), SSL_SOURCE_GRSIM);
}

TEST(ProtoFixture, GeometryWithout2026FieldsStillParses) {
  // Old senders omit fields 16/17: they must read as absent, not as zero-filled.
  auto f = decode_exact<SSL_GeometryFieldSize>("08 e0 5d 10 a8 46 18 88 0e 20 b4 01 28 ac 02");
  EXPECT_FALSE(f.has_boundary_width_goal_line());
  EXPECT_FALSE(f.has_goal_substitution_area_width());
}

TEST(ProtoFixture, LegacyWrapper) {
  auto w = decode_exact<RoboCup2014Legacy::Wrapper::SSL_WrapperPacket>(
      "0a 16"                         // 1 detection, 22 bytes (same message as current)
      "  08 01"                       //   1 frame_number = 1
      "  11 00 00 00 00 00 00 f0 3f"  //   2 t_capture = 1.0
      "  19 00 00 00 00 00 00 f8 3f"  //   3 t_sent = 1.5
      "  20 00"                       //   4 camera_id = 0
      "12 2a"                         // 2 geometry (legacy), 42 bytes
      "  0a 28"                       //   1 field (legacy), 40 bytes, all int32 required
      "    08 0a"                     //     1 line_width = 10
      "    10 e0 5d"                  //     2 field_length = 12000
      "    18 a8 46"                  //     3 field_width = 9000
      "    20 ac 02"                  //     4 boundary_width = 300
      "    28 a9 03"                  //     5 referee_width = 425
      "    30 88 0e"                  //     6 goal_width = 1800
      "    38 b4 01"                  //     7 goal_depth = 180
      "    40 14"                     //     8 goal_wall_width = 20
      "    48 f4 03"                  //     9 center_circle_radius = 500
      "    50 e8 07"                  //     10 defense_radius = 1000
      "    58 f4 03"                  //     11 defense_stretch = 500
      "    60 c8 01"                  //     12 free_kick_from_defense_dist = 200
      "    68 e8 07"                  //     13 penalty_spot_from_field_line_dist = 1000
      "    70 90 03");                //     14 penalty_line_from_spot_dist = 400
  EXPECT_EQ(w.detection().t_sent(), 1.5);
  EXPECT_EQ(w.geometry().field().referee_width(), 425);
  EXPECT_EQ(w.geometry().field().defense_stretch(), 500);
  EXPECT_EQ(w.geometry().field().penalty_line_from_spot_dist(), 400);
}

}  // namespace
}  // namespace sslkit
