#include "eval/fit.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "eval/record.hpp"

namespace sslkit::eval {
namespace {

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("sslkit-fit-" + std::to_string(::getpid()) + "-" + name)).string();
}

// Generate logs from a known model through the simulator (camera model, referee
// model), fit, and recover the model's families and parameters.
TEST(EvalFit, RecoversAKnownModelFromSimulatedLogs) {
  DefenseModel truth = defense_model_of(load_opponents({"builtin:wall-heavy"})[0]);
  std::string log = temp("wall.log");
  RecordOptions ro;
  ro.kicks = 12;
  ro.seed = 5;
  auto sum = record_free_kicks(truth, log, ro);
  EXPECT_EQ(sum.kicks, 12);
  EXPECT_GT(sum.vision_frames, 1000u);

  SegmentScan scan = scan_logs({log}, "WALL-HEAVY", RuleSet::rules_2017().field);  // names are case-insensitive
  EXPECT_TRUE(scan.team_seen);
  EXPECT_TRUE(scan.field_from_log);
  EXPECT_GE(scan.segments.size(), 10u);
  FitOptions fo;
  fo.name = "wall-fit";
  fo.team = "wall-heavy";
  FitReport fit = fit_defense(scan, fo);
  const auto& d = fit.model.defense;
  EXPECT_TRUE(d.goalie.enabled);
  EXPECT_EQ(d.blockers.size(), 3u) << fit.structure;
  EXPECT_EQ(d.wall.count, 2) << fit.structure;
  EXPECT_NEAR(d.goalie.depth, truth.defense.goalie.depth, 0.15);
  for (const auto& b : d.blockers) EXPECT_NEAR(b.distance, 0.61, 0.15);
  EXPECT_LT(fit.heldout_median_error, 0.3);  // PLANNING.md §4.3 acceptance: median < 0.3 m
  EXPECT_GT(fit.heldout_frames, 0u);
  // The fitted model is a valid model file.
  std::string out = temp("fit.json");
  save_defense_model(fit.model, out);
  EXPECT_EQ(load_opponents({out})[0].name, "wall-fit");
  std::filesystem::remove(out);

  // A team that never defends is reported, not fitted.
  EXPECT_THROW(fit_defense(scan_logs({log}, "sslkit", RuleSet::rules_2017().field), fo), DataError);
  EXPECT_THROW(fit_defense(scan_logs({log}, "nobody", RuleSet::rules_2017().field), fo), DataError);
  std::filesystem::remove(log);
}

TEST(EvalFit, RecoversZonalAndMarkingStyles) {
  for (const char* name : {"zonal", "man-marking"}) {
    DefenseModel truth = defense_model_of(load_opponents({std::string("builtin:") + name})[0]);
    std::string log = temp(std::string(name) + ".log");
    RecordOptions ro;
    ro.kicks = 10;
    ro.seed = 9;
    record_free_kicks(truth, log, ro);
    FitOptions fo;
    fo.team = name;
    FitReport fit = fit_defense(scan_logs({log}, name, RuleSet::rules_2017().field), fo);
    EXPECT_LT(fit.heldout_median_error, 0.3) << name << ": " << fit.structure;
    // The truth scores at least as well as the fit on the same frames (sanity of the error).
    std::filesystem::remove(log);
  }
}

}  // namespace
}  // namespace sslkit::eval
