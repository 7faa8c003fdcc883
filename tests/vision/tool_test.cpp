// The real ssl-vision-fuse binary on a small generated log: exit codes, world
// and tracked output, referee passed through.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/log_file.hpp"
#include "io/stream.hpp"
#include "sim/scenario.hpp"
#include "sslkit.pb.h"

using namespace sslkit;

namespace {
std::string tool() { return std::string(SSLKIT_TOOLS_DIR) + "/ssl-vision-fuse"; }
int run(const std::string& args) {
  const int rc = std::system((tool() + " " + args + " 2>/dev/null").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
}  // namespace

TEST(VisionTool, FusesALogIntoWorldAndTrackedStreams) {
  if (!std::filesystem::exists(tool())) GTEST_SKIP() << "ssl-vision-fuse not built";
  const auto dir = std::filesystem::temp_directory_path() / ("sslkit_vision_tool_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string log = (dir / "in.log").string(), world = (dir / "w.jsonl").string(),
                    tracked = (dir / "t.pb").string();
  {
    LogWriter w(log);
    sim::GenerateOptions o;
    o.scenarios = {"free-kick"};
    o.duration = 3;
    o.truth_rate = 0;
    sim::ScenarioSink s;
    s.log = [&](std::int64_t t, int type, const std::string& p) { w.write(t, type, p); };
    sim::generate(o, s);
    w.commit();
  }
  ASSERT_EQ(run("--in " + log + " -o " + world + " --tracked " + tracked + " --rate 100"), 0);
  EnvelopeReader r(world);
  Envelope env;
  int worlds = 0, referees = 0;
  while (r.next(env)) worlds += env.has_world(), referees += env.has_referee();
  EXPECT_GT(worlds, 200);  // ~100 Hz for ~3 s
  EXPECT_LT(worlds, 400);
  EXPECT_GT(referees, 0);  // passed through
  EnvelopeReader t(tracked);
  int packets = 0;
  while (t.next(env)) {
    ASSERT_TRUE(env.has_tracked());
    EXPECT_EQ(env.tracked().tracked_frame().capabilities_size(), 3);
    ++packets;
  }
  EXPECT_EQ(packets, worlds);
  EXPECT_EQ(run("--in " + log + " --rate -5"), 2);  // usage error
  EXPECT_EQ(run("--in " + (dir / "missing.log").string() + " -o " + world), 1);
  std::filesystem::remove_all(dir);
}
