// ssl-logcut as a binary: stream conversion round trips, stdin/stdout, exit codes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/log_file.hpp"
#include "logcut/match.hpp"
#include "run_tool.hpp"

namespace sslkit {
namespace {
namespace fs = std::filesystem;
using testing::run_tool;

class LogcutTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("logcut-tool-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    LogWriter w(path("m.log"));
    for (const auto& i : logcut::test::match(4)) w.write(i.rec);
    w.commit();
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  static std::string slurp(const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
  fs::path dir_;
};

TEST_F(LogcutTool, JsonAndBinaryStreamsConvertLosslessly) {
  ASSERT_EQ(run_tool("ssl-logcut", {"cut", path("m.log"), "-o", path("a.jsonl")}).status, 0);
  ASSERT_EQ(run_tool("ssl-logcut", {"cut", path("a.jsonl"), "-o", path("b.pb")}).status, 0);
  auto r = run_tool("ssl-logcut", {"cut", path("b.pb"), "-o", path("c.jsonl")});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string a = slurp(path("a.jsonl"));
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, slurp(path("c.jsonl")));
  EXPECT_NE(a, slurp(path("b.pb")));
  // As a filter: stdin to stdout, the format of the input by default or --format.
  auto f = run_tool("ssl-logcut", {"cut"}, slurp(path("b.pb")));
  EXPECT_EQ(f.status, 0) << f.err;
  EXPECT_EQ(f.out, slurp(path("b.pb")));
  auto j = run_tool("ssl-logcut", {"cut", "-", "--format", "json"}, slurp(path("b.pb")));
  EXPECT_EQ(j.status, 0) << j.err;
  EXPECT_EQ(j.out, a);
  // Back to a log, byte for byte.
  ASSERT_EQ(run_tool("ssl-logcut", {"cut", path("c.jsonl"), "-o", path("d.log")}).status, 0);
  EXPECT_EQ(slurp(path("d.log")), slurp(path("m.log")));
  // 'cut' is the default command.
  auto d = run_tool("ssl-logcut", {path("m.log"), "--type", "referee", "--format", "json"});
  EXPECT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(std::count(d.out.begin(), d.out.end(), '\n'), 40);
}

TEST_F(LogcutTool, ExitCodes) {
  // 0: a clean cut; info in text and JSON.
  EXPECT_EQ(run_tool("ssl-logcut", {"cut", path("m.log"), "--from", "+1s", "-o", path("x.log")}).status, 0);
  auto info = run_tool("ssl-logcut", {"info", path("m.log"), "--json"});
  EXPECT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("\"restarts\""), std::string::npos);
  // 1: damage was skipped (a truncated log), with the offset in the message.
  std::string data = slurp(path("m.log"));
  std::ofstream(path("t.log"), std::ios::binary) << data.substr(0, data.size() - 7);
  auto t = run_tool("ssl-logcut", {"cut", path("t.log"), "-o", path("y.log")});
  EXPECT_EQ(t.status, 1);
  EXPECT_NE(t.err.find("ssl-logcut: warning: truncated record"), std::string::npos) << t.err;
  EXPECT_NE(t.err.find("t.log: bytes "), std::string::npos) << t.err;
  EXPECT_TRUE(fs::exists(path("y.log")));  // everything before the damage is kept
  EXPECT_EQ(run_tool("ssl-logcut", {"info", path("t.log")}).status, 1);
  // 1: an input that cannot be opened; an already indexed log.
  EXPECT_EQ(run_tool("ssl-logcut", {"cut", path("nope.log"), "-o", path("z.log")}).status, 1);
  EXPECT_FALSE(fs::exists(path("z.log")));
  EXPECT_EQ(run_tool("ssl-logcut", {"index", path("x.log")}).status, 0);
  auto twice = run_tool("ssl-logcut", {"index", path("x.log")});
  EXPECT_EQ(twice.status, 1);
  EXPECT_NE(twice.err.find("already"), std::string::npos) << twice.err;
  // 2: usage errors, found before anything is written.
  EXPECT_EQ(run_tool("ssl-logcut", {"cut", path("m.log"), "--command", "FREE_KICK", "-o", path("u.log")}).status, 2);
  EXPECT_EQ(run_tool("ssl-logcut", {"cut", path("m.log"), "--from", "yesterday", "-o", path("u.log")}).status, 2);
  EXPECT_EQ(run_tool("ssl-logcut", {"cut", path("m.log"), "--before", "1s", "-o", path("u.log")}).status, 2);
  EXPECT_EQ(run_tool("ssl-logcut", {"cut", path("m.log"), "--split", "--command", "STOP"}).status, 2);
  EXPECT_EQ(run_tool("ssl-logcut", {"cut", path("m.log"), "-o", path("u.txt")}).status, 2);
  EXPECT_FALSE(fs::exists(path("u.log")));
  auto same = run_tool("ssl-logcut", {"cut", path("m.log"), "-o", path("m.log")});
  EXPECT_EQ(same.status, 2);
  EXPECT_NE(same.err.find("overwrite an input"), std::string::npos) << same.err;
  EXPECT_EQ(slurp(path("m.log")), data);
}

}  // namespace
}  // namespace sslkit
