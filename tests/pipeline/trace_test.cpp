// The diagnostic kick trace of `ssl-evaluate run` (SSLKIT_KICK_TRACE, lib/eval/kick_sim.hpp):
// one "kick" line per kick with its ball events and one "plan" line per planner decision.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "run_tool.hpp"

namespace {

TEST(PipelineKickTrace, EveryKickAndPlannerDecisionIsTraced) {
  const std::string path = ::testing::TempDir() + "sslkit_kick_trace.jsonl";
  std::remove(path.c_str());
  ASSERT_EQ(setenv("SSLKIT_KICK_TRACE", path.c_str(), 1), 0);
  const auto r = sslkit::testing::run_tool(
      "ssl-evaluate", {"run", "--fast", "--kicks", "3", "--opponents", "builtin:zonal", "--policy", "planner",
                       "--seed", "7", "--threads", "1", "-q"});
  unsetenv("SSLKIT_KICK_TRACE");
  ASSERT_EQ(r.status, 0) << r.err;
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
  std::remove(path.c_str());
}

}  // namespace
