// ssl-evaluate generate end to end: same seed -> byte-identical log and truth; the
// log is a valid SSL log with geometry, detections and referee messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/log_file.hpp"
#include "io/stream.hpp"
#include "run_tool.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tmp(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("sslkit-generate-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace

TEST(PipelineGenerate, SameSeedGivesByteIdenticalFiles) {
  using sslkit::testing::run_tool;
  std::vector<std::string> base = {"generate", "-s", "static,chips,free-kick", "--duration", "1.5",
                                   "--rules", "div-b", "--cameras", "4", "--seed", "5"};
  auto a = base, b = base;
  for (auto* v : {&a, &b}) {
    std::string tag = v == &a ? "a" : "b";
    v->insert(v->end(), {"-o", tmp(tag + ".log.gz"), "--truth", tmp(tag + ".truth.jsonl")});
  }
  auto ra = run_tool("ssl-evaluate", a), rb = run_tool("ssl-evaluate", b);
  ASSERT_EQ(ra.status, 0) << ra.err;
  ASSERT_EQ(rb.status, 0) << rb.err;
  std::string la = slurp(tmp("a.log.gz")), lb = slurp(tmp("b.log.gz"));
  ASSERT_GT(la.size(), 1000u);
  EXPECT_EQ(la, lb);
  EXPECT_EQ(slurp(tmp("a.truth.jsonl")), slurp(tmp("b.truth.jsonl")));

  sslkit::LogReader in(tmp("a.log.gz"));
  sslkit::LogRecord rec;
  int geometry = 0, detections = 0, referee = 0;
  std::int64_t last = 0;
  while (in.next(rec)) {
    EXPECT_GE(rec.t_ns, last);
    last = rec.t_ns;
    if (rec.type == 4) {
      SSL_WrapperPacket p;
      ASSERT_TRUE(p.ParseFromString(rec.payload));
      geometry += p.has_geometry();
      detections += p.has_detection();
    } else if (rec.type == 3) {
      Referee r;
      ASSERT_TRUE(r.ParseFromString(rec.payload));
      ++referee;
    }
  }
  EXPECT_FALSE(in.damaged());
  EXPECT_GE(geometry, 3);          // one per scenario at least
  EXPECT_GT(detections, 3 * 300);  // 4 cameras x 75 Hz x 1.5 s x 3 scenarios, minus nothing
  EXPECT_GT(referee, 3 * 10);
  sslkit::EnvelopeReader truth(tmp("a.truth.jsonl"));
  sslkit::Envelope env;
  int samples = 0;
  while (truth.next(env)) samples += env.has_truth();
  EXPECT_GE(samples, 3 * 150);
}

TEST(PipelineGenerate, BadOptionsAreUsageErrors) {
  using sslkit::testing::run_tool;
  auto r = run_tool("ssl-evaluate", {"generate", "-s", "nope", "-o", tmp("x.log")});
  EXPECT_EQ(r.status, 2);
  r = run_tool("ssl-evaluate", {"generate", "--cameras", "0", "-o", tmp("x.log")});
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(std::filesystem::exists(tmp("x.log")));
}
