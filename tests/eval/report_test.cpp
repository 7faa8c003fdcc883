#include "eval/report.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace sslkit::eval {
namespace {

// A report with made-up but fully specified kicks, optionally only one shard.
Report sample(std::uint32_t kicks, Shard shard = {}) {
  Report r;
  r.config = {{"seed", 7}, {"kicks", kicks}, {"rules", "2017"}, {"mode", "fast"},
              {"field", {{"length", 9.0}, {"width", 6.0}, {"goal_width", 1.0}, {"goal_depth", 0.18},
                         {"penalty_area_depth", 1.0}, {"penalty_area_width", 2.5},
                         {"boundary_width", 0.7}, {"defense_stretch", 0.5},
                         {"defense_shape", "quarter_circles"}}}};
  r.coverage.count = shard.count;
  r.coverage.present = {shard.index};
  for (std::string opp : {"wall-heavy", "zonal"}) {
    for (std::string pol : {"primitive", "planner"}) {
      Cell c{opp, pol, {}};
      for (std::uint32_t i = 0; i < kicks; ++i) {
        if (!shard.holds(i)) continue;
        Rng rng = Rng::derive(7, i * 31 + opp.size() * 7 + pol.size());
        KickRecord k;
        k.index = i;
        k.outcome = kAllOutcomes[rng.below(kOutcomeCount)];
        k.zone = rng.chance(0.5) ? "corner" : "side";
        k.restart = {rng.uniform(-4.5, 4.5), rng.uniform(-3, 3)};
        if (rng.chance(0.6)) k.shot_origin = Vec2(rng.uniform(0, 4.5), rng.uniform(-3, 3));
        k.quantize();
        c.kicks.push_back(k);
      }
      r.cells.push_back(c);
    }
  }
  return r;
}

TEST(EvalReport, JsonRoundTripIsExact) {
  Report r = sample(50);
  std::string text = report_json_text(r);
  Report back = report_from_json(nlohmann::json::parse(text), "mem");
  EXPECT_EQ(report_json_text(back), text);
  ASSERT_EQ(back.cells.size(), 4u);
  EXPECT_EQ(back.cells[0].counts(), report_from_json(nlohmann::json::parse(text), "m").cells[0].counts());
  // Summary fields are present for jq users.
  auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["results"][0]["kicks"], 50);
  EXPECT_TRUE(j["results"][0]["ci95"].is_array());
}

TEST(EvalReport, ShardsMergeIntoTheUnshardedReport) {
  const std::uint32_t n = 37;
  std::string whole = report_json_text(sample(n));
  for (std::uint32_t count : {2u, 3u, 5u}) {
    std::vector<Report> parts;
    for (std::uint32_t k = count; k >= 1; --k) parts.push_back(sample(n, Shard{k, count}));  // any order
    Report merged = merge_reports(parts, {});
    EXPECT_EQ(report_json_text(merged), whole) << count << " shards";
  }
  // A partial merge stays partial and says so.
  Report partial = merge_reports({sample(n, Shard{1, 3}), sample(n, Shard{3, 3})}, {});
  EXPECT_FALSE(partial.coverage.complete());
  EXPECT_EQ(partial.coverage.present, (std::vector<std::uint32_t>{1, 3}));
  EXPECT_NE(format_table(partial).find("shards 1 3 of 3"), std::string::npos);
  // ... and merging in the last shard completes it.
  EXPECT_EQ(report_json_text(merge_reports({partial, sample(n, Shard{2, 3})}, {})), whole);
}

TEST(EvalReport, MergeRejectsMismatches) {
  Report a = sample(10, Shard{1, 2}), b = sample(10, Shard{2, 2});
  EXPECT_THROW(merge_reports({a, a}, {"a", "a2"}), DataError);  // shard twice
  Report c = b;
  c.config["seed"] = 8;
  EXPECT_THROW(merge_reports({a, c}, {"a", "c"}), DataError);  // other run
  Report d = sample(10, Shard{2, 3});
  EXPECT_THROW(merge_reports({a, d}, {"a", "d"}), DataError);  // other split
  Report e = b;
  e.coverage.present = {3};
  e.coverage.count = 2;
  // A duplicated kick (hand-edited file) is caught even with distinct shard labels.
  Report f = sample(10, Shard{1, 2});
  f.coverage.present = {2};
  EXPECT_THROW(merge_reports({a, f}, {"a", "f"}), DataError);
  EXPECT_THROW(merge_reports({}, {}), UsageError);
}

TEST(EvalReport, LoadRejectsBadInputNamingTheField) {
  auto good = to_json(sample(5));
  auto expect_error = [](const nlohmann::json& j, const std::string& needle) {
    try {
      report_from_json(j, "x.json");
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const DataError& e) {
      EXPECT_NE(e.message().find(needle), std::string::npos) << e.message();
      EXPECT_NE(e.message().find("x.json"), std::string::npos);
    }
  };
  auto j = good;
  j["results"][0]["goals"] = 999;
  expect_error(j, "do not match");
  j = good;
  j["results"][1]["records"][0][1] = "scored";
  expect_error(j, "unknown outcome");
  j = good;
  j["results"][0]["records"][1][0] = 0;
  expect_error(j, "strictly increasing");
  j = good;
  j.erase("config");
  expect_error(j, "config");
  j = good;
  j["sslkit_report"] = 2;
  expect_error(j, "version");
  j = good;
  j["results"][0]["records"][0][3] = "far";
  expect_error(j, "must be a number");
  j = good;
  j["coverage"]["present"] = {0};
  expect_error(j, "out of range");
  expect_error(nlohmann::json::array(), "object");
}

TEST(EvalReport, ReadReportFileErrors) {
  auto dir = std::filesystem::temp_directory_path() / ("sslkit-eval-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string bad = (dir / "bad.json").string();
  { std::ofstream(bad) << "{ not json"; }
  EXPECT_THROW(read_report_file(bad), DataError);
  EXPECT_THROW(read_report_file((dir / "missing.json").string()), Error);
  std::string good = (dir / "good.json").string();
  write_text_atomic(good, report_json_text(sample(4)));
  EXPECT_EQ(report_json_text(read_report_file(good)), report_json_text(sample(4)));
  // No temp file left behind.
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 2);
  EXPECT_THROW(write_text_atomic((dir / "no/such/dir/x.json").string(), "x"), Error);
  std::filesystem::remove_all(dir);
}

TEST(EvalReport, TableAndMarkdownShowRatesAndIntervals) {
  Report r;
  r.config = {{"seed", 1}, {"kicks", 200}};
  Cell c{"kiks-like", "primitive", {}};
  for (std::uint32_t i = 0; i < 200; ++i)
    c.kicks.push_back({i, i < 14 ? Outcome::kGoal : Outcome::kSaved, "side", {1, 1}, std::nullopt});
  r.cells.push_back(c);
  std::string t = format_table(r);
  EXPECT_NE(t.find("kiks-like"), std::string::npos);
  EXPECT_NE(t.find("7.0%"), std::string::npos);
  EXPECT_NE(t.find("[ 4.2,  11.4]"), std::string::npos) << t;
  EXPECT_NE(t.find("186"), std::string::npos);
  std::string md = format_markdown(r);
  EXPECT_NE(md.find("| kiks-like | primitive | 200 | 14 | 7.0 % | [4.2, 11.4] | 186 |"), std::string::npos) << md;
}

TEST(EvalReport, SvgIsDeterministicAndComplete) {
  Report r = sample(40);
  std::string a = format_svg(r), b = format_svg(report_from_json(to_json(r), "m"));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.rfind("<svg", 0), 0u);
  EXPECT_NE(a.find("</svg>\n"), std::string::npos);
  // One bar per cell, one dot per recorded shot.
  std::size_t bars = 0, dots = 0, shots = 0;
  for (std::size_t p = a.find("\"><title>"); p != std::string::npos; p = a.find("\"><title>", p + 1)) ++bars;
  for (std::size_t p = a.find("r=\"2.5\""); p != std::string::npos; p = a.find("r=\"2.5\"", p + 1)) ++dots;
  for (const auto& c : r.cells)
    for (const auto& k : c.kicks) shots += k.shot_origin.has_value();
  EXPECT_EQ(bars, r.cells.size());
  EXPECT_EQ(dots, shots);
  EXPECT_NE(a.find("wall-heavy"), std::string::npos);
  // 2017 field: quarter-circle defence areas are drawn as arcs.
  EXPECT_NE(a.find(" A "), std::string::npos);
}

TEST(EvalReport, MinRateParsingAndChecking) {
  EXPECT_DOUBLE_EQ(MinRate::parse("0.2").rate, 0.2);
  EXPECT_DOUBLE_EQ(MinRate::parse("20%").rate, 0.2);
  auto m = MinRate::parse("planner@zonal=15%");
  EXPECT_EQ(m.policy, "planner");
  EXPECT_EQ(m.opponent, "zonal");
  EXPECT_EQ(MinRate::parse("planner=0.1").opponent, "");
  EXPECT_EQ(MinRate::parse("@zonal=0.1").opponent, "zonal");
  EXPECT_THROW(MinRate::parse("1.5"), UsageError);
  EXPECT_THROW(MinRate::parse("abc"), UsageError);
  EXPECT_THROW(MinRate::parse("planner="), UsageError);
  EXPECT_THROW(MinRate::parse("=0.1"), UsageError);

  Report r;
  Cell good{"zonal", "planner", {}}, bad{"zonal", "primitive", {}};
  for (std::uint32_t i = 0; i < 10; ++i) {
    good.kicks.push_back({i, i < 3 ? Outcome::kGoal : Outcome::kOut, "side", {0, 0}, std::nullopt});
    bad.kicks.push_back({i, i < 1 ? Outcome::kGoal : Outcome::kOut, "side", {0, 0}, std::nullopt});
  }
  r.cells = {good, bad};
  EXPECT_TRUE(check_min_rates(r, {MinRate::parse("planner=0.3")}).empty());
  EXPECT_EQ(check_min_rates(r, {MinRate::parse("0.2")}).size(), 1u);
  EXPECT_EQ(check_min_rates(r, {MinRate::parse("0.5")}).size(), 2u);
  EXPECT_EQ(check_min_rates(r, {MinRate::parse("random=0.1")}).size(), 1u);  // matches nothing
}

TEST(EvalReport, ShardParsing) {
  Shard s = Shard::parse("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  EXPECT_TRUE(s.holds(1));
  EXPECT_TRUE(s.holds(6));
  EXPECT_FALSE(s.holds(2));
  for (const char* bad : {"0/2", "3/2", "1/0", "x/2", "2", "1/", "-1/2", "1/2/3", "1/9999999"})
    EXPECT_THROW(Shard::parse(bad), UsageError) << bad;
}

}  // namespace
}  // namespace sslkit::eval
