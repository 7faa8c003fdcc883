// The diagnostic kick trace of `ssl-evaluate run` (SSLKIT_KICK_TRACE, lib/eval/kick_sim.hpp):
// one "kick" line per kick with its ball events and one "plan" line per planner decision.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "run_tool.hpp"

namespace {

// Checks a trace of 3 kicks against zonal with the planner.
void expect_three_kick_trace(const std::string& path) {
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  int kicks = 0, plans = 0, with_robots = 0;
  for (std::string line; std::getline(in, line);) {
    ASSERT_EQ(line.front(), '{') << line;
    ASSERT_EQ(line.back(), '}') << line;
    EXPECT_NE(line.find("\"o\":\"zonal\""), std::string::npos) << line;
    if (line.find("\"kind\":\"kick\"") != std::string::npos) {
      ++kicks;
      EXPECT_NE(line.find("\"outcome\":"), std::string::npos);
      // Our place kick is an event, with every robot's state at it.
      with_robots += line.find("\"e\":\"kick\"") != std::string::npos && line.find("\"robots\":") != std::string::npos;
    } else if (line.find("\"kind\":\"plan\"") != std::string::npos) {
      ++plans;
    }
  }
  EXPECT_EQ(kicks, 3);
  EXPECT_GE(plans, 3);
  EXPECT_GE(with_robots, 1);
}

const std::vector<std::string> kThreeKicks = {"run",     "--fast", "--kicks", "3", "--opponents", "builtin:zonal",
                                              "--policy", "planner", "--seed", "7", "--threads",   "1", "-q"};

TEST(PipelineKickTrace, EveryKickAndPlannerDecisionIsTraced) {
  const std::string path = ::testing::TempDir() + "sslkit_kick_trace.jsonl";
  std::remove(path.c_str());
  ASSERT_EQ(setenv("SSLKIT_KICK_TRACE", path.c_str(), 1), 0);
  const auto r = sslkit::testing::run_tool("ssl-evaluate", kThreeKicks);
  unsetenv("SSLKIT_KICK_TRACE");
  ASSERT_EQ(r.status, 0) << r.err;
  expect_three_kick_trace(path);
  std::remove(path.c_str());
}

TEST(PipelineKickTrace, TraceOptionWritesTheSameTrace) {
  const std::string path = ::testing::TempDir() + "sslkit_kick_trace_opt.jsonl";
  std::remove(path.c_str());
  auto args = kThreeKicks;
  args.insert(args.end(), {"--trace", path});
  const auto r = sslkit::testing::run_tool("ssl-evaluate", args);
  ASSERT_EQ(r.status, 0) << r.err;
  expect_three_kick_trace(path);
  // A second run replaces the file instead of appending to it.
  ASSERT_EQ(sslkit::testing::run_tool("ssl-evaluate", args).status, 0);
  expect_three_kick_trace(path);
  std::remove(path.c_str());
}

TEST(PipelineKickTrace, UnwritableTraceFileIsAnError) {
  auto args = kThreeKicks;
  args.insert(args.end(), {"--trace", "/nonexistent-dir/trace.jsonl"});
  const auto r = sslkit::testing::run_tool("ssl-evaluate", args);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("/nonexistent-dir"), std::string::npos) << r.err;
}

}  // namespace
