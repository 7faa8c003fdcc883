// The commands as library calls, on real files in a temporary directory.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/diag.hpp"
#include "core/error.hpp"
#include "io/log_file.hpp"
#include "io/stream.hpp"
#include "logcut/run.hpp"
#include "logcut/wire.hpp"
#include "match.hpp"

namespace sslkit::logcut {
namespace {
using namespace test;
namespace fs = std::filesystem;

class LogcutRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("logcut-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static void write_log(const std::string& p, const std::vector<Item>& items) {
    LogWriter w(p);
    for (const auto& i : items) w.write(i.rec.t_ns, i.rec.type, i.payload());
    w.commit();
  }
  static std::string slurp(const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
  static void spit(const std::string& p, const std::string& data) {
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f << data;
  }
  static std::vector<LogRecord> read_all(const std::string& p, std::size_t* damage = nullptr) {
    LogReaderOptions o;
    o.on_damage = [](const LogDamage&) {};
    LogReader r(p, o);
    std::vector<LogRecord> out;
    LogRecord rec;
    while (r.next(rec)) out.push_back(rec);
    if (damage) *damage = r.damage_count();
    return out;
  }
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  static void expect_same(const std::vector<LogRecord>& a, const std::vector<LogRecord>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].t_ns, b[i].t_ns) << i;
      EXPECT_EQ(a[i].type, b[i].type) << i;
      EXPECT_EQ(a[i].payload, b[i].payload) << i;
    }
  }
  fs::path dir_;
};

CutRequest request(std::vector<std::string> in, std::string out) {
  CutRequest r;
  r.inputs = std::move(in);
  r.output = std::move(out);
  r.progress = false;
  return r;
}

TEST(LogcutNaming, NumberedNamesAndFormats) {
  EXPECT_EQ(numbered_name("cut.log", 1), "cut-001.log");
  EXPECT_EQ(numbered_name("dir.x/cut.log.gz", 12), "dir.x/cut-012.log.gz");
  EXPECT_EQ(numbered_name("out", 3), "out-003");
  EXPECT_EQ(numbered_name("a/.hidden.pb", 2), "a/.hidden-002.pb");
  EXPECT_EQ(format_from_name("x.log.gz"), OutputFormat::kLog);
  EXPECT_EQ(format_from_name("x.jsonl"), OutputFormat::kJson);
  EXPECT_EQ(format_from_name("x.pb.gz"), OutputFormat::kPb);
  EXPECT_FALSE(format_from_name("x.txt"));
  EXPECT_THROW(parse_output_format("xml"), UsageError);
}

TEST_F(LogcutRun, TimeCutOfFilesMatchesTheEngine) {
  auto items = match();
  write_log(path("m.log"), items);
  auto req = request({path("m.log")}, path("cut.log.gz"));
  req.cut.from = parse_time_spec("+5s");
  req.cut.to = parse_time_spec("+9s");
  auto res = run_cut(req);
  EXPECT_EQ(res.damage, 0u);
  EXPECT_EQ(res.stats.segments, 1);
  auto got = read_all(path("cut.log.gz"));
  expect_same(got, run_cut(items, req.cut).all());
  EXPECT_EQ(slurp(path("cut.log.gz")).substr(0, 2), "\x1f\x8b");
  EXPECT_EQ(files(), (std::vector<std::string>{"cut.log.gz", "m.log"}));  // no temp files left
}

TEST_F(LogcutRun, MergesSeveralFiles) {
  auto items = match(12);
  std::vector<Item> vis, ref;
  for (const auto& i : items) (i.rec.type == 3 ? ref : vis).push_back(i);
  write_log(path("vision.log"), vis);
  write_log(path("ref.log"), ref);
  auto res = run_cut(request({path("vision.log"), path("ref.log")}, path("all.log")));
  EXPECT_EQ(res.damage, 0u);
  std::vector<LogRecord> want;
  for (const auto& i : items) want.push_back(i.record());
  expect_same(read_all(path("all.log")), want);
}

TEST_F(LogcutRun, SplitWritesNumberedSelfContainedFiles) {
  write_log(path("m.log"), match());
  auto req = request({path("m.log")}, path("kick.log"));
  req.cut.commands = parse_command_list("DIRECT_FREE");
  req.cut.until = parse_command_list("STOP");
  req.cut.split = true;
  auto res = run_cut(req);
  EXPECT_EQ(res.stats.segments, 4);
  ASSERT_EQ(res.outputs.size(), 4u);
  EXPECT_EQ(files(), (std::vector<std::string>{"kick-001.log", "kick-002.log", "kick-003.log", "kick-004.log",
                                               "m.log"}));
  for (const auto& f : res.outputs) {
    auto recs = read_all(f);
    ASSERT_FALSE(recs.empty());
    EXPECT_TRUE(scan_vision(recs[0].payload).has_geometry) << f;
  }
  req.output = "-";
  EXPECT_THROW(run_cut(req), UsageError);
}

TEST_F(LogcutRun, IndexWritesTheStandardIndexAndRefusesTwiceAndGzip) {
  write_log(path("m.log"), match(6));
  const auto before = slurp(path("m.log"));
  auto n = run_index(path("m.log"));
  EXPECT_EQ(n, read_all(path("m.log")).size());
  const auto after = slurp(path("m.log"));
  ASSERT_EQ(after.size(), before.size() + 16 + 8 * n + 15);
  EXPECT_EQ(after.substr(0, before.size()), before);
  EXPECT_EQ(after.substr(after.size() - 7), "INDEXED");
  // Record header: t = 0, type 6, size 8N + 15; the first offset is 16.
  const char* idx = after.data() + before.size();
  EXPECT_EQ(get_be64(idx), 0u);
  EXPECT_EQ(get_be32(idx + 8), 6u);
  EXPECT_EQ(get_be32(idx + 12), 8 * n + 15);
  EXPECT_EQ(get_be64(idx + 16), 16u);
  EXPECT_EQ(get_be64(after.data() + after.size() - 15), 16 + 8 * n + 15);
  EXPECT_THROW(run_index(path("m.log")), Error);
  EXPECT_EQ(slurp(path("m.log")), after);
  write_log(path("m.log.gz"), match(1));
  EXPECT_THROW(run_index(path("m.log.gz")), Error);
  // The index is not copied into a cut, and info sees it.
  auto res = run_cut(request({path("m.log")}, path("copy.log")));
  EXPECT_EQ(res.stats.index_dropped, 0u);  // the reader skips it already
  EXPECT_EQ(slurp(path("copy.log")), before);
  EXPECT_EQ(run_info({path("m.log")}, false).index_records, 1u);
}

TEST_F(LogcutRun, SeekingWithTheIndexGivesTheSameCut) {
  write_log(path("m.log"), match());
  run_index(path("m.log"));
  struct Case {
    const char* from;
    const char* to;
    const char* cmd;
    std::int64_t before;
  };
  const Case cases[] = {{"+17s", "+25s", nullptr, 0},
                        {"+9s", nullptr, "DIRECT_FREE", 1 * kS},
                        {"+8.5s", "+27s", "DIRECT_FREE_YELLOW", 0},  // starts inside a free kick
                        {"+0s", "+1s", nullptr, 0}};
  int k = 0;
  for (const auto& c : cases) {
    auto req = request({path("m.log")}, path("seek" + std::to_string(k) + ".log"));
    req.cut.from = parse_time_spec(c.from);
    if (c.to) req.cut.to = parse_time_spec(c.to);
    if (c.cmd) {
      req.cut.commands = parse_command_list(c.cmd);
      req.cut.until = parse_command_list("STOP");
      req.cut.before_ns = c.before;
    }
    auto seeked = run_cut(req);
    auto plain_req = req;
    plain_req.use_index = false;
    plain_req.output = path("plain" + std::to_string(k) + ".log");
    auto plain = run_cut(plain_req);
    EXPECT_TRUE(plain.seeked.empty());
    if (std::string(c.from) != "+0s") {
      EXPECT_EQ(seeked.seeked.size(), 1u) << c.from;
    }
    EXPECT_EQ(slurp(req.output), slurp(plain_req.output)) << c.from;
    EXPECT_GT(read_all(req.output).size(), 1u) << c.from;
    ++k;
  }
}

// Memory stays bounded with an index too: one with more offsets than the request
// holds is not loaded, and the cut reads the whole log instead (same output).
TEST_F(LogcutRun, IndexLargerThanTheBoundIsNotLoaded) {
  write_log(path("m.log"), match(4));
  const std::uint64_t n = run_index(path("m.log"));
  ASSERT_GT(n, 100u);
  EXPECT_THROW(read_index(path("m.log"), n - 1), DataError);
  ASSERT_TRUE(read_index(path("m.log"), n));
  auto req = request({path("m.log")}, path("seek.log"));
  req.cut.from = parse_time_spec("+3s");
  auto seeked = run_cut(req);
  EXPECT_EQ(seeked.seeked.size(), 1u);
  auto capped_req = req;
  capped_req.output = path("capped.log");
  capped_req.max_index_entries = n - 1;
  auto capped = run_cut(capped_req);
  EXPECT_TRUE(capped.seeked.empty());
  EXPECT_EQ(capped.damage, 0u);
  EXPECT_EQ(slurp(capped_req.output), slurp(req.output));
  EXPECT_GT(read_all(req.output).size(), 1u);
}

// An index that readers would refuse as an oversized record is never written.
TEST_F(LogcutRun, IndexBeyondTheRecordCapIsRefused) {
  write_log(path("m.log"), match(1));
  const std::string before = slurp(path("m.log"));
  const std::size_t records = read_all(path("m.log")).size();
  const std::size_t fits = records * 8 + 15;  // the index payload of this log
  EXPECT_THROW(append_index(path("m.log"), fits - 1), Error);
  EXPECT_EQ(slurp(path("m.log")), before);  // untouched
  EXPECT_EQ(append_index(path("m.log"), fits), records);
}

TEST_F(LogcutRun, NonLogInputIsReportedAndSkipped) {
  write_log(path("m.log"), match(2));
  spit(path("notes.log"), "this is not a log file at all\n");
  std::vector<std::string> warnings;
  auto res = run_cut(request({path("notes.log"), path("m.log")}, path("out.log")));
  EXPECT_EQ(res.damage, 1u);
  EXPECT_EQ(read_all(path("out.log")).size(), read_all(path("m.log")).size());
  // Nothing readable at all: an error, and no output file.
  EXPECT_THROW(run_cut(request({path("notes.log")}, path("none.log"))), DataError);
  EXPECT_FALSE(fs::exists(path("none.log")));
}

TEST_F(LogcutRun, TruncatedDataKeepsEverythingBefore) {
  auto items = match(2);
  write_log(path("m.log"), items);
  std::string data = slurp(path("m.log"));
  spit(path("trunc.log"), data.substr(0, data.size() - 10));
  auto res = run_cut(request({path("trunc.log")}, path("out.log")));
  EXPECT_EQ(res.damage, 1u);
  EXPECT_EQ(read_all(path("out.log")).size(), items.size() - 1);
  // A truncated gzip stream: everything that inflated is kept.
  write_log(path("m.log.gz"), items);
  std::string gz = slurp(path("m.log.gz"));
  spit(path("trunc.log.gz"), gz.substr(0, gz.size() * 2 / 3));
  auto g = run_cut(request({path("trunc.log.gz")}, path("outg.log")));
  EXPECT_GE(g.damage, 1u);
  auto got = read_all(path("outg.log"));
  EXPECT_GT(got.size(), items.size() / 3);
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].payload, items[i].payload());
}

TEST_F(LogcutRun, AbsurdSizeAndGarbageKeepBothSides) {
  auto items = match(2);
  write_log(path("m.log"), items);
  std::string data = slurp(path("m.log"));
  auto recs = read_all(path("m.log"));
  // Record 100: size field set to 0x7fffffff (absurd). Record 300: 37 garbage bytes before it.
  std::string bad = data;
  put_be32(bad.data() + recs[100].offset + 12, 0x7fffffffu);
  std::string garbage(37, '\xa5');
  bad.insert(recs[300].offset, garbage);
  spit(path("bad.log"), bad);
  auto res = run_cut(request({path("bad.log")}, path("out.log")));
  EXPECT_EQ(res.damage, 2u);
  auto got = read_all(path("out.log"));
  // Only the record with the broken header is lost.
  ASSERT_EQ(got.size(), items.size() - 1);
  for (std::size_t i = 0; i < got.size(); ++i) {
    std::size_t src = i < 100 ? i : i + 1;
    EXPECT_EQ(got[i].payload, items[src].payload()) << i;
  }
}

TEST_F(LogcutRun, OutputIsAtomicAndNeverAnInput) {
  write_log(path("m.log"), match(2));
  const auto original = slurp(path("m.log"));
  EXPECT_THROW(run_cut(request({path("m.log")}, path("m.log"))), UsageError);
  fs::create_directories(dir_ / "sub");
  EXPECT_THROW(run_cut(request({path("m.log")}, path("sub/../m.log"))), UsageError);
  fs::create_symlink(path("m.log"), path("link.log"));
  EXPECT_THROW(run_cut(request({path("m.log")}, path("link.log"))), UsageError);
  EXPECT_EQ(slurp(path("m.log")), original);
  // A failed cut leaves an existing output untouched and no temporary file behind.
  spit(path("old.log"), "old contents");
  EXPECT_THROW(run_cut(request({path("m.log"), path("missing.log")}, path("old.log"))), Error);
  EXPECT_EQ(slurp(path("old.log")), "old contents");
  fs::remove(path("link.log"));
  EXPECT_EQ(files(), (std::vector<std::string>{"m.log", "old.log", "sub"}));
  // Bytes that are neither a log nor JSON are read as a binary stream: damage, exit 1.
  spit(path("junk.bin"), "junk");
  EXPECT_GE(run_cut(request({path("junk.bin")}, path("j.log"))).damage, 1u);
  fs::remove(path("junk.bin"));
  fs::remove(path("j.log"));
  // A successful one replaces it.
  run_cut(request({path("m.log")}, path("old.log")));
  EXPECT_EQ(slurp(path("old.log")), original);
  EXPECT_EQ(files(), (std::vector<std::string>{"m.log", "old.log", "sub"}));
}

TEST_F(LogcutRun, StreamsConvertLosslessly) {
  auto items = match(3);
  write_log(path("m.log"), items);
  run_cut(request({path("m.log")}, path("a.jsonl")));
  run_cut(request({path("a.jsonl")}, path("b.pb")));
  run_cut(request({path("b.pb")}, path("c.jsonl")));
  run_cut(request({path("c.jsonl")}, path("d.log")));
  EXPECT_EQ(slurp(path("a.jsonl")), slurp(path("c.jsonl")));
  EXPECT_EQ(slurp(path("d.log")), slurp(path("m.log")));
  // Filters work on streams too.
  auto req = request({path("b.pb")}, path("ref.jsonl"));
  req.cut.kinds = parse_kind_list("referee");
  auto res = run_cut(req);
  EXPECT_EQ(res.stats.items_out, 30u);
  // Envelope payloads without a log type stay in streams, and leave logs with a count.
  Envelope world;
  world.set_t_ns(kT0 + 5);
  world.set_source("ssl-vision-fuse");
  world.mutable_world()->set_frame_number(7);
  {
    EnvelopeWriter w(path("w.jsonl"), StreamFormat::kJson);
    w.write(world);
    w.commit();
  }
  auto wres = run_cut(request({path("w.jsonl"), path("b.pb")}, path("merged.pb")));
  EXPECT_EQ(wres.stats.items_out, items.size() + 1);
  auto lres = run_cut(request({path("w.jsonl")}, path("w.log")));
  EXPECT_EQ(lres.not_loggable, 1u);
  auto tres = run_cut([&] {
    auto r = request({path("merged.pb")}, path("worlds.jsonl"));
    r.cut.kinds = parse_kind_list("world");
    return r;
  }());
  EXPECT_EQ(tres.stats.items_out, 1u);
  EXPECT_EQ(slurp(path("worlds.jsonl")), slurp(path("w.jsonl")));
}

TEST_F(LogcutRun, InfoOfFiles) {
  write_log(path("m.log"), match());
  auto in = run_info({path("m.log")}, false);
  EXPECT_EQ(in.messages, 6310u);
  EXPECT_EQ(in.restarts.size(), 5u);
  EXPECT_EQ(in.damage_count, 0u);
  spit(path("t.log"), slurp(path("m.log")).substr(0, 5000));
  auto t = run_info({path("t.log")}, false);
  EXPECT_EQ(t.damage_count, 1u);
  ASSERT_EQ(t.damage.size(), 1u);
  EXPECT_NE(t.damage[0].find("t.log: bytes "), std::string::npos) << t.damage[0];
}

// Real SSL-Vision packets from grSim (bytes no one in this project produced).
class LogcutGrsim : public LogcutRun {
 protected:
  std::string grsim(const char* name) {
    std::string p = std::string("/work/shared/data/grsim/") + name;
    if (!fs::exists(p)) return {};
    return p;
  }
};

TEST_F(LogcutGrsim, InfoCutAndIndexOnRealLogs) {
  std::string kicks = grsim("grsim-kicks.log.gz"), still = grsim("grsim-static.log.gz");
  if (kicks.empty() || still.empty()) GTEST_SKIP() << "grSim logs not found in /work/shared/data/grsim/";
  auto in = run_info({kicks}, false);
  EXPECT_EQ(in.damage_count, 0u);
  EXPECT_GT(in.messages, 2000u);
  ASSERT_EQ(in.cameras.size(), 4u);
  for (const auto& c : in.cameras) EXPECT_NEAR(c.rate_hz(), 59.3, 1.5);
  EXPECT_NEAR(static_cast<double>(in.duration_ns()) * 1e-9, 9.0, 4.0);
  // Decompress into a plain log (a cut without filters is a copy), index it and seek.
  auto copy = run_cut(request({kicks}, path("kicks.log")));
  EXPECT_EQ(copy.stats.items_out, in.messages);
  run_index(path("kicks.log"));
  auto req = request({path("kicks.log")}, path("seek.log"));
  req.cut.from = parse_time_spec("+4s");
  req.cut.to = parse_time_spec("+6s");
  req.cut.cameras = {1};
  auto seeked = run_cut(req);
  EXPECT_EQ(seeked.seeked.size(), 1u);
  auto direct_req = req;
  direct_req.inputs = {kicks};
  direct_req.output = path("direct.log");
  run_cut(direct_req);
  EXPECT_EQ(slurp(path("seek.log")), slurp(path("direct.log")));
  auto got = read_all(path("seek.log"));
  ASSERT_GT(got.size(), 100u);
  EXPECT_TRUE(scan_vision(got[0].payload).has_geometry);
  // Cut of a cut equals the direct cut: time window, then camera.
  auto w = request({kicks}, path("window.log"));
  w.cut.from = req.cut.from;
  w.cut.to = req.cut.to;
  run_cut(w);
  auto c2 = request({path("window.log")}, path("window-cam.log"));
  c2.cut.cameras = {1};
  run_cut(c2);
  EXPECT_EQ(slurp(path("window-cam.log")), slurp(path("direct.log")));
  // Merging the two real logs keeps every message.
  auto m = run_cut(request({kicks, still}, path("both.log.gz")));
  EXPECT_EQ(m.stats.items_out, in.messages + run_info({still}, false).messages);
}

}  // namespace
}  // namespace sslkit::logcut
