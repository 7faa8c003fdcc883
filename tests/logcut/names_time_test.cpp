#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "logcut/names.hpp"
#include "logcut/time_spec.hpp"
#include "logcut/wire.hpp"
#include "records.hpp"

namespace sslkit::logcut {
namespace {

TEST(LogcutNames, CommandsIncludingDeprecated) {
  EXPECT_EQ(parse_command("DIRECT_FREE_YELLOW"), 8);
  EXPECT_EQ(parse_command("stop"), 1);
  EXPECT_EQ(parse_command("INDIRECT_FREE_YELLOW"), 10);
  EXPECT_EQ(parse_command("INDIRECT_FREE_BLUE"), 11);
  EXPECT_EQ(parse_command("GOAL_YELLOW"), 14);
  EXPECT_EQ(parse_command("GOAL_BLUE"), 15);
  EXPECT_EQ(parse_command("BALL_PLACEMENT_BLUE"), 17);
  EXPECT_FALSE(parse_command("DIRECT_FREE"));
  EXPECT_EQ(command_name(9), "DIRECT_FREE_BLUE");
  EXPECT_EQ(command_name(99), "COMMAND_99");
  EXPECT_EQ(command_colour(8), Colour::kYellow);
  EXPECT_EQ(command_colour(17), Colour::kBlue);
  EXPECT_EQ(command_colour(1), Colour::kNone);
}

TEST(LogcutNames, CommandListsAndColourlessBases) {
  auto pats = parse_command_list("direct_free, STOP");
  ASSERT_EQ(pats.size(), 2u);
  EXPECT_TRUE(matches_any(pats, 8, Colour::kNone, false));
  EXPECT_TRUE(matches_any(pats, 9, Colour::kNone, false));
  EXPECT_TRUE(matches_any(pats, 1, Colour::kNone, false));
  EXPECT_FALSE(matches_any(pats, 2, Colour::kNone, false));
  // With --team the base takes the team's colour; a literal stays literal.
  EXPECT_TRUE(matches_any(pats, 9, Colour::kBlue, true));
  EXPECT_FALSE(matches_any(pats, 8, Colour::kBlue, true));
  EXPECT_FALSE(matches_any(pats, 8, Colour::kNone, true));
  EXPECT_TRUE(matches_any(pats, 1, Colour::kNone, true));
  EXPECT_THROW(parse_command_list("DIRECT_FREEE"), UsageError);
  EXPECT_THROW(parse_command_list(","), UsageError);
}

TEST(LogcutNames, StagesAndKinds) {
  EXPECT_EQ(parse_stage("NORMAL_SECOND_HALF"), 4);
  EXPECT_EQ(parse_stage("penalty_shootout"), 12);
  EXPECT_EQ(stage_name(13), "POST_GAME");
  EXPECT_THROW(parse_stage_list("HALFTIME"), UsageError);
  EXPECT_EQ(parse_kind_list("vision,referee,tracker,legacy,index,7"),
            (std::vector<int>{4, 3, 5, 2, 6, 7}));
  EXPECT_EQ(parse_kind("world"), kKindWorld);
  EXPECT_EQ(kind_name(4), "vision");
  EXPECT_EQ(kind_name(42), "type_42");
  EXPECT_THROW(parse_kind_list("video"), UsageError);
}

TEST(LogcutTime, Durations) {
  EXPECT_EQ(parse_duration_ns("1s"), 1'000'000'000);
  EXPECT_EQ(parse_duration_ns("500ms"), 500'000'000);
  EXPECT_EQ(parse_duration_ns("250us"), 250'000);
  EXPECT_EQ(parse_duration_ns("10ns"), 10);
  EXPECT_EQ(parse_duration_ns("2m"), 120'000'000'000);
  EXPECT_EQ(parse_duration_ns("1.5h"), 5'400'000'000'000);
  EXPECT_EQ(parse_duration_ns("1m30s"), 90'000'000'000);
  EXPECT_EQ(parse_duration_ns("2.25"), 2'250'000'000);
  EXPECT_EQ(parse_duration_ns("0.000000001s"), 1);
  for (const char* bad : {"", "s", "1x", "-1s", "1.2.3s", "5 3s", "ms5"})
    EXPECT_THROW(parse_duration_ns(bad), UsageError) << bad;
}

TEST(LogcutTime, TimeSpecs) {
  auto rel = parse_time_spec("+12.5s");
  EXPECT_TRUE(rel.relative);
  EXPECT_EQ(rel.ns, 12'500'000'000);
  EXPECT_EQ(rel.resolve(1000), 12'500'001'000);
  auto unix_t = parse_time_spec("1700000000.25");
  EXPECT_FALSE(unix_t.relative);
  EXPECT_EQ(unix_t.ns, 1'700'000'000'250'000'000);
  EXPECT_EQ(parse_time_spec("1700000000s").ns, 1'700'000'000'000'000'000);
  // 2023-11-14T22:13:20Z is Unix 1700000000.
  EXPECT_EQ(parse_time_spec("2023-11-14T22:13:20Z").ns, 1'700'000'000'000'000'000);
  EXPECT_EQ(parse_time_spec("2023-11-14T22:13:20.5").ns, 1'700'000'000'500'000'000);
  EXPECT_EQ(parse_time_spec("2023-11-15 00:13:20+02:00").ns, 1'700'000'000'000'000'000);
  EXPECT_EQ(parse_time_spec("1970-01-01").ns, 0);
  EXPECT_EQ(format_iso_time(1'700'000'000'250'000'000), "2023-11-14T22:13:20.250Z");
  EXPECT_EQ(format_iso_time(0), "1970-01-01T00:00:00.000Z");
  for (const char* bad : {"", "+", "abc", "2023-13-01T00:00:00Z", "2023-11-14T25:00:00Z", "2023-11-14Tx",
                          "12:00", "1700000000.5q"})
    EXPECT_THROW(parse_time_spec(bad), UsageError) << bad;
}

TEST(LogcutWire, ScansVisionPackets) {
  using namespace test;
  auto v = scan_vision(vision_payload(kT0, 3, true));
  EXPECT_TRUE(v.ok);
  EXPECT_TRUE(v.has_detection);
  EXPECT_FALSE(v.has_geometry);
  EXPECT_EQ(v.camera_id, 3u);
  EXPECT_EQ(v.balls, 1u);
  EXPECT_DOUBLE_EQ(v.t_capture, static_cast<double>(kT0) * 1e-9);
  auto g = scan_vision(geometry_payload());
  EXPECT_TRUE(g.ok);
  EXPECT_TRUE(g.has_geometry);
  EXPECT_FALSE(g.has_detection);
  auto top = scan_vision(vision_payload(kT0, 3, true), false);
  EXPECT_TRUE(top.ok);
  EXPECT_EQ(top.balls, 0u);  // not looked at
  // Truncated and garbage bytes are not well-formed.
  std::string p = vision_payload(kT0, 3, true);
  EXPECT_FALSE(scan_vision(p.substr(0, p.size() - 3)).ok);
  EXPECT_FALSE(scan_vision(std::string("\xff\xff\xff", 3)).ok);
  EXPECT_TRUE(scan_vision("").ok);
}

// The inline geometry test the cutter uses must answer exactly as the full scan,
// also for the packets its fast path does not take and for damaged bytes.
TEST(LogcutWire, GeometryTestAgreesWithTheScan) {
  using namespace test;
  auto full = [](std::string_view p) {
    VisionScan s = scan_vision(p, false);
    return s.ok && s.has_geometry;
  };
  const std::string det = vision_payload(kT0, 3, true);
  const std::string geo = geometry_payload();
  std::vector<std::string> cases = {det, geo, det + geo, geo + det, "", std::string("\x0a\x00", 2),
                                    std::string("\x0a\x01", 2), std::string("\x0a\xff\xff\xff\xff\xff\x01", 7)};
  for (std::size_t cut = 0; cut <= det.size(); ++cut) cases.push_back(det.substr(0, cut));
  for (std::size_t cut = 0; cut <= geo.size(); cut += 7) cases.push_back((det + geo).substr(0, det.size() + cut));
  sslkit::Rng rng(4);
  for (int i = 0; i < 2000; ++i) {
    std::string p = i % 2 ? det : det + geo;
    p[rng.next() % p.size()] = static_cast<char>(rng.next());
    cases.push_back(p);
  }
  int geometry = 0;
  for (const auto& p : cases) {
    EXPECT_EQ(vision_has_geometry(p), full(p)) << testing::PrintToString(p);
    geometry += full(p);
  }
  EXPECT_GT(geometry, 100);  // both answers are well represented
  EXPECT_TRUE(vision_has_geometry(geo));
  EXPECT_FALSE(vision_has_geometry(det));
}

TEST(LogcutWire, ScansRefereeMessagesLikeTheParser) {
  using namespace test;
  Ref r;
  r.stage = Referee::NORMAL_SECOND_HALF;
  r.command = Referee::INDIRECT_FREE_BLUE;  // deprecated 11
  r.counter = 77;
  r.yellow = "TIGERs Mannheim";
  r.blue = "ER-Force";
  r.yellow_score = 3;
  r.blue_score = 2;
  std::string p = referee_payload(kT0, r);
  auto s = scan_referee(p);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.stage, 4);
  EXPECT_EQ(s.command, 11);
  EXPECT_EQ(s.command_counter, 77u);
  EXPECT_EQ(s.yellow_name, "TIGERs Mannheim");
  EXPECT_EQ(s.blue_name, "ER-Force");
  EXPECT_EQ(s.yellow_score, 3u);
  EXPECT_EQ(s.blue_score, 2u);
  EXPECT_FALSE(scan_referee(p.substr(0, p.size() - 4)).ok);
  EXPECT_FALSE(scan_referee("").ok);  // no command, no stage
  EXPECT_FALSE(scan_referee(vision_payload(kT0, 1)).ok);
}

}  // namespace
}  // namespace sslkit::logcut
