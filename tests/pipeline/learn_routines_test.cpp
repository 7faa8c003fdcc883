// `ssl-evaluate learn-routines` as a user runs it: the table on stdout, the decisions as JSON,
// the screen as a report that `merge` reads, and usage errors naming the option.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_tool.hpp"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PipelineLearnRoutines, TinyScreenPrintsTheTableAndWritesItsReports) {
  namespace fs = std::filesystem;
  const std::string dir = ::testing::TempDir() + "sslkit_learn_routines";
  fs::remove_all(dir);
  const std::string json = dir + "-learn.json", screen = dir + "-screen.json", md = dir + "-screen.md";
  const auto r = sslkit::testing::run_tool(
      "ssl-evaluate", {"learn-routines", "--fast", "--opponents", "builtin:zonal", "--candidates",
                       "side-direct-shot,corner-short", "--kicks", "4", "--confirm-kicks", "3", "--seed", "3",
                       "--threads", "1", "-o", dir, "--json", json, "--screen-json", screen});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("zonal: planner"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("confirmation: table"), std::string::npos) << r.out;
  const std::string j = slurp(json);
  EXPECT_NE(j.find("\"best_fixed\""), std::string::npos);
  EXPECT_NE(j.find("\"confirm_seed\""), std::string::npos);
  // 3 kicks cannot be significant: no file, but the directory exists.
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_FALSE(fs::exists(dir + "/zonal.json"));
  // The screen is an ordinary report: planner and both routines, 4 kicks each.
  const auto m = sslkit::testing::run_tool("ssl-evaluate", {"merge", screen, "--md", md});
  ASSERT_EQ(m.status, 0) << m.err;
  const std::string table = slurp(md);
  EXPECT_NE(table.find("fixed:corner-short"), std::string::npos) << table;
  EXPECT_NE(table.find("fixed:side-direct-shot"), std::string::npos) << table;
  fs::remove_all(dir);
  for (const auto& f : {json, screen, md}) std::remove(f.c_str());
}

TEST(PipelineLearnRoutines, UnknownRoutineIsAUsageError) {
  const auto r = sslkit::testing::run_tool(
      "ssl-evaluate", {"learn-routines", "--fast", "--candidates", "no-such-routine", "--kicks", "1", "-o",
                       ::testing::TempDir() + "sslkit_learn_routines_bad"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("no routine 'no-such-routine'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--candidates"), std::string::npos) << r.err;
}

}  // namespace
