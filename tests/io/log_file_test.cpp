#include "io/log_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "io/fixture.hpp"
#include "ssl_vision_wrapper.pb.h"

namespace sslkit {
namespace {
using test::be32;
using test::be64;
using test::log_header;
using test::log_record;

struct Collected {
  std::vector<LogRecord> records;
  std::vector<LogDamage> damage;
};

LogReaderOptions collecting(Collected& c) {
  LogReaderOptions o;
  o.on_damage = [&c](const LogDamage& d) { c.damage.push_back(d); };
  return o;
}

Collected read_bytes(const std::string& bytes, LogReaderOptions o = {}) {
  Collected c;
  auto user = o.on_damage;
  o.on_damage = [&c](const LogDamage& d) { c.damage.push_back(d); };
  LogReader r(std::make_unique<MemorySource>(bytes, "mem.log"), o);
  LogRecord rec;
  while (r.next(rec)) c.records.push_back(rec);
  EXPECT_EQ(r.damaged(), !c.damage.empty());
  return c;
}

const std::int64_t kT0 = 1700000000000000000LL;  // 2023-11, ns

TEST(IoLogFile, ReadsHandBuiltFixture) {
  // Header: "SSL_LOG_FILE" 00 00 00 01; records: t (8, BE), type (4, BE), size (4, BE), payload.
  std::string bytes = test::unhex(
      "53 53 4c 5f 4c 4f 47 5f 46 49 4c 45  00 00 00 01"   // SSL_LOG_FILE, version 1
      "17 9a 18 2a 4f 6c 00 00  00 00 00 04  00 00 00 03"  // t=0x179a182a4f6c0000, type 4, size 3
      "61 62 63"                                           // "abc"
      "17 9a 18 2a 4f 6c 00 01  00 00 00 03  00 00 00 00"  // t+1, type 3, empty
      "17 9a 18 2a 4f 6c 00 02  00 00 00 05  00 00 00 02"  // t+2, type 5, size 2
      "00 ff");
  Collected c = read_bytes(bytes);
  ASSERT_EQ(c.records.size(), 3u);
  EXPECT_TRUE(c.damage.empty());
  EXPECT_EQ(c.records[0].t_ns, 0x179a182a4f6c0000LL);
  EXPECT_EQ(c.records[0].type, 4);
  EXPECT_EQ(c.records[0].payload, "abc");
  EXPECT_EQ(c.records[0].offset, 16u);
  EXPECT_EQ(c.records[1].type, 3);
  EXPECT_EQ(c.records[1].payload, "");
  EXPECT_EQ(c.records[1].offset, 35u);
  EXPECT_EQ(c.records[2].t_ns, 0x179a182a4f6c0002LL);
  EXPECT_EQ(c.records[2].payload, std::string("\x00\xff", 2));
  EXPECT_EQ(c.records[2].offset, 51u);
}

TEST(IoLogFile, RejectsWhatIsNotALog) {
  EXPECT_THROW(LogReader(std::make_unique<MemorySource>("")), DataError);
  EXPECT_THROW(LogReader(std::make_unique<MemorySource>("{\"t_ns\":1}\n")), DataError);
  EXPECT_THROW(LogReader(std::make_unique<MemorySource>("SSL_LOG_FI")), DataError);
  try {
    LogReader r(std::make_unique<MemorySource>(log_header(2), "v2.log"));
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("version 2"), std::string::npos);
    EXPECT_EQ(e.where(), "v2.log: offset 12");
  }
}

TEST(IoLogFile, TruncatedLastRecordKeepsEverythingBefore) {
  std::string bytes = log_header() + log_record(kT0, 4, "first") + log_record(kT0 + 1, 4, "second");
  std::uint64_t third = bytes.size();
  bytes += log_record(kT0 + 2, 4, "third record payload").substr(0, 16 + 5);
  Collected c = read_bytes(bytes);
  ASSERT_EQ(c.records.size(), 2u);
  EXPECT_EQ(c.records[1].payload, "second");
  ASSERT_EQ(c.damage.size(), 1u);
  EXPECT_EQ(c.damage[0].begin, third);
  EXPECT_EQ(c.damage[0].end, bytes.size());
  EXPECT_NE(c.damage[0].what.find("truncated record"), std::string::npos) << c.damage[0].what;
  EXPECT_NE(c.damage[0].where().find("mem.log: bytes " + std::to_string(third)), std::string::npos);
}

TEST(IoLogFile, TruncatedRecordHeader) {
  std::string bytes = log_header() + log_record(kT0, 4, "x") + std::string("\x17\x9a\x18", 3);
  Collected c = read_bytes(bytes);
  ASSERT_EQ(c.records.size(), 1u);
  ASSERT_EQ(c.damage.size(), 1u);
  EXPECT_EQ(c.damage[0].begin, 16u + 17u);
  EXPECT_NE(c.damage[0].what.find("only 3 of 16"), std::string::npos);
}

TEST(IoLogFile, AbsurdAndNegativeSizesAreSkippedNotAllocated) {
  std::string good1 = log_record(kT0, 4, "before");
  std::string bad_big = be64(kT0 + 1) + be32(4) + be32(0x7fffffff);  // 2 GiB claimed
  std::string bad_neg = be64(kT0 + 2) + be32(4) + be32(0xfffffff0);  // -16
  std::string good2 = log_record(kT0 + 3, 4, "after");
  std::string good3 = log_record(kT0 + 4, 3, "last");
  std::string bytes = log_header() + good1 + bad_big + good2 + bad_neg + good3;
  Collected c = read_bytes(bytes);
  ASSERT_EQ(c.records.size(), 3u);
  EXPECT_EQ(c.records[0].payload, "before");
  EXPECT_EQ(c.records[1].payload, "after");
  EXPECT_EQ(c.records[2].payload, "last");
  ASSERT_EQ(c.damage.size(), 2u);
  EXPECT_NE(c.damage[0].what.find("exceeds the cap"), std::string::npos) << c.damage[0].what;
  EXPECT_EQ(c.damage[0].begin, 16 + good1.size());
  EXPECT_EQ(c.damage[0].end, 16 + good1.size() + 16);  // exactly the bad header skipped
  EXPECT_NE(c.damage[1].what.find("negative record size -16"), std::string::npos) << c.damage[1].what;
}

TEST(IoLogFile, SizeCapIsConfigurable) {
  std::string bytes = log_header() + log_record(kT0, 4, std::string(100, 'a')) + log_record(kT0 + 1, 4, "ok");
  LogReaderOptions o;
  o.max_record = 50;
  Collected c = read_bytes(bytes, o);
  ASSERT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.records[0].payload, "ok");
  ASSERT_EQ(c.damage.size(), 1u);
  EXPECT_EQ(c.damage[0].begin, 16u);
  EXPECT_EQ(c.damage[0].end, 16u + 116u);
}

TEST(IoLogFile, GarbageInTheMiddleIsSkippedWithItsRange) {
  std::string bytes = log_header();
  for (int i = 0; i < 5; ++i) bytes += log_record(kT0 + i * 16000000, 4, "before" + std::to_string(i));
  std::uint64_t g0 = bytes.size();
  Rng rng(42);
  std::string garbage;
  for (int i = 0; i < 1000; ++i) garbage.push_back(static_cast<char>(rng.below(256)));
  bytes += garbage;
  std::uint64_t g1 = bytes.size();
  for (int i = 0; i < 5; ++i) bytes += log_record(kT0 + (10 + i) * 16000000, 4, "after" + std::to_string(i));
  Collected c = read_bytes(bytes);
  ASSERT_EQ(c.records.size(), 10u);
  EXPECT_EQ(c.records[4].payload, "before4");
  EXPECT_EQ(c.records[5].payload, "after0");
  EXPECT_EQ(c.records[5].offset, g1);
  ASSERT_EQ(c.damage.size(), 1u);
  EXPECT_EQ(c.damage[0].begin, g0);
  EXPECT_EQ(c.damage[0].end, g1);
  EXPECT_NE(c.damage[0].what.find("skipped 1000 bytes"), std::string::npos) << c.damage[0].what;
}

TEST(IoLogFile, GarbageToTheEnd) {
  std::string bytes = log_header() + log_record(kT0, 4, "only") + std::string(500, '\xee');
  Collected c = read_bytes(bytes);
  ASSERT_EQ(c.records.size(), 1u);
  ASSERT_EQ(c.damage.size(), 1u);
  EXPECT_EQ(c.damage[0].begin, 16u + 20u);
  EXPECT_EQ(c.damage[0].end, bytes.size());
}

TEST(IoLogFile, ResyncCanBeDisabled) {
  std::string bytes = log_header() + log_record(kT0, 4, "a") + std::string(40, '\xff') + log_record(kT0 + 1, 4, "b");
  LogReaderOptions o;
  o.resync = false;
  Collected c = read_bytes(bytes, o);
  EXPECT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.damage.size(), 1u);
}

TEST(IoLogFile, RealTimeJumpIsNotDamage) {
  // A recorder paused for two days: the next header confirms the new time.
  std::int64_t jump = 2LL * 24 * 3600 * 1000000000;
  std::string bytes = log_header() + log_record(kT0, 4, "a") + log_record(kT0 + jump, 4, "b") +
                      log_record(kT0 + jump + 1, 4, "c");
  Collected c = read_bytes(bytes);
  EXPECT_EQ(c.records.size(), 3u);
  EXPECT_TRUE(c.damage.empty());
}

TEST(IoLogFile, QtNullArraySizeIsAnEmptyPayload) {
  std::string bytes = log_header() + be64(kT0) + be32(0) + be32(0xffffffff) + log_record(kT0 + 1, 4, "z");
  Collected c = read_bytes(bytes);
  ASSERT_EQ(c.records.size(), 2u);
  EXPECT_EQ(c.records[0].payload, "");
  EXPECT_TRUE(c.damage.empty());
}

TEST(IoLogFile, WriterIsByteExactAndRoundTrips) {
  test::TempDir dir;
  std::string expected = log_header() + log_record(kT0, 4, "abc") + log_record(kT0 + 5, 3, "") +
                         log_record(-1, 99, std::string("\0\1\2", 3));
  {
    LogWriter w(dir / "a.log");
    w.write(kT0, 4, "abc");
    w.write(kT0 + 5, 3, "");
    w.write(-1, 99, std::string("\0\1\2", 3));
    EXPECT_FALSE(std::filesystem::exists(dir / "a.log")) << "atomic: nothing before commit";
    w.commit();
  }
  EXPECT_EQ(test::read_file(dir / "a.log"), expected);
  // read -> write gives the same bytes, through gzip too.
  {
    LogReader r(dir / "a.log");
    LogWriter w(dir / "b.log.gz");
    LogRecord rec;
    while (r.next(rec)) w.write(rec);
    w.commit();
  }
  EXPECT_TRUE(is_gzip_magic(test::read_file(dir / "b.log.gz")));
  {
    LogReader r(dir / "b.log.gz");
    LogWriter w(dir / "c.log");
    LogRecord rec;
    while (r.next(rec)) w.write(rec);
    EXPECT_FALSE(r.damaged());
    w.commit();
  }
  EXPECT_EQ(test::read_file(dir / "c.log"), expected);
}

TEST(IoLogFile, WriterWithoutCommitLeavesNothing) {
  test::TempDir dir;
  {
    LogWriter w(dir / "x.log.gz");
    w.write(kT0, 4, "abc");
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(IoLogFile, TruncatedGzipInTheMiddleOfAMessage) {
  test::TempDir dir;
  std::string payload(3000, 'p');
  const int n = 400;
  {
    LogWriterOptions o;
    o.out.level = 1;
    LogWriter w(dir / "full.log.gz", o);
    Rng rng(5);
    for (int i = 0; i < n; ++i) {
      for (auto& ch : payload) ch = static_cast<char>('a' + rng.below(20));  // barely compressible
      w.write(kT0 + i * 1000, 4, payload);
    }
    w.commit();
  }
  {  // the clean file: no damage (exit status 0 in a tool)
    Collected c;
    LogReader r(dir / "full.log.gz", collecting(c));
    LogRecord rec;
    int k = 0;
    while (r.next(rec)) ++k;
    EXPECT_EQ(k, n);
    EXPECT_FALSE(r.damaged());
  }
  std::string gz = test::read_file(dir / "full.log.gz");
  test::write_file(dir / "cut.log.gz", gz.substr(0, gz.size() * 6 / 10));
  Collected c;
  LogReader r(dir / "cut.log.gz", collecting(c));
  LogRecord rec;
  std::uint64_t expect_offset = 16;
  int k = 0;
  while (r.next(rec)) {
    EXPECT_EQ(rec.offset, expect_offset);
    EXPECT_EQ(rec.t_ns, kT0 + k * 1000);
    expect_offset += 16 + payload.size();
    ++k;
  }
  EXPECT_GT(k, n / 3);
  EXPECT_LT(k, n);
  EXPECT_TRUE(r.damaged());  // a tool turns this into exit status 1
  ASSERT_EQ(c.damage.size(), 1u);
  const LogDamage& d = c.damage[0];
  EXPECT_EQ(d.begin, expect_offset) << "damage starts at the first incomplete record";
  EXPECT_NE(d.what.find("truncated record"), std::string::npos) << d.what;
  EXPECT_NE(d.what.find("truncated gzip stream"), std::string::npos) << d.what;
  EXPECT_NE(d.what.find("compressed offset"), std::string::npos) << d.what;
  EXPECT_NE(d.where().find("cut.log.gz"), std::string::npos);
}

TEST(IoLogFile, RealGrsimLogs) {
  const std::string dir = "/work/shared/data/grsim/";
  for (const char* name : {"grsim-static.log.gz", "grsim-kicks.log.gz"}) {
    std::string path = dir + name;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "real grSim log not available: " << path;
    Collected c;
    LogReader r(path, collecting(c));
    LogRecord rec;
    int n = 0, geometry = 0, detection = 0;
    std::int64_t last = 0;
    while (r.next(rec)) {
      ++n;
      EXPECT_EQ(rec.type, 4);
      EXPECT_GE(rec.t_ns, last);
      last = rec.t_ns;
      SSL_WrapperPacket p;
      ASSERT_TRUE(p.ParseFromString(rec.payload)) << name << " record at offset " << rec.offset;
      geometry += p.has_geometry();
      detection += p.has_detection();
    }
    EXPECT_TRUE(c.damage.empty()) << name << ": " << (c.damage.empty() ? "" : c.damage[0].what);
    EXPECT_GT(n, 600) << name;
    EXPECT_GT(detection, 600) << name;
    EXPECT_GT(geometry, 5) << name;
  }
}

// A log of `total` bytes generated on the fly, like a pipe: no seek, nothing stored.
class GeneratedLog : public ByteSource {
 public:
  explicit GeneratedLog(std::uint64_t total) : total_(total) {
    head_ = log_header();
    rec_ = log_record(kT0, 4, std::string(4000, 'v'));
  }
  std::size_t read(void* buf, std::size_t n) override {
    auto* p = static_cast<char*>(buf);
    std::size_t done = 0;
    while (done < n && pos_ < total_) {
      std::size_t k;
      if (pos_ < head_.size()) {
        k = std::min(n - done, head_.size() - static_cast<std::size_t>(pos_));
        std::memcpy(p + done, head_.data() + pos_, k);
      } else {
        std::size_t in_rec = static_cast<std::size_t>((pos_ - head_.size()) % rec_.size());
        k = std::min({n - done, rec_.size() - in_rec, static_cast<std::size_t>(total_ - pos_)});
        std::memcpy(p + done, rec_.data() + in_rec, k);
      }
      done += k;
      pos_ += k;
    }
    return done;
  }
  const std::string& name() const override { return name_; }
  std::uint64_t offset() const override { return pos_; }

 private:
  std::uint64_t total_, pos_ = 0;
  std::string head_, rec_, name_ = "generated";
};

long max_rss_kb() {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

TEST(IoLogFile, ConstantMemoryOn200MB) {
  const std::uint64_t records = 50000;
  const std::uint64_t total = 16 + records * 4016;  // ~200 MB
  long before = max_rss_kb();
  Collected c;
  LogReader r(std::make_unique<GeneratedLog>(total), collecting(c));
  LogRecord rec;
  std::uint64_t n = 0;
  while (r.next(rec)) ++n;
  EXPECT_EQ(n, records);
  EXPECT_TRUE(c.damage.empty());
  long grown_mb = (max_rss_kb() - before) / 1024;
  // A generous bound: the reader's window starts at 64 KiB; 200 MB read must not show up.
  EXPECT_LT(grown_mb, 32) << "peak RSS grew by " << grown_mb << " MB while streaming 200 MB";
}

TEST(IoLogFile, IndexIsWrittenReadAndUsedForSeeking) {
  test::TempDir dir;
  std::vector<std::string> payloads = {"zero", "one", "", "three-three"};
  {
    LogWriterOptions o;
    o.write_index = true;
    LogWriter w(dir / "i.log", o);
    for (std::size_t i = 0; i < payloads.size(); ++i) w.write(kT0 + static_cast<std::int64_t>(i), 4, payloads[i]);
    w.commit();
  }
  std::string bytes = test::read_file(dir / "i.log");
  // Hand-check the tail: record header t=0, type 6, size 8*4+15=47; 4 offsets; length 16+47=63; INDEXED.
  std::string expected_index = be64(0) + be32(6) + be32(47) + be64(16) + be64(36) + be64(55) + be64(71) + be64(63) +
                               "INDEXED";
  ASSERT_GE(bytes.size(), expected_index.size());
  EXPECT_EQ(test::hex(bytes.substr(bytes.size() - expected_index.size())), test::hex(expected_index));

  auto idx = read_index(dir / "i.log");
  ASSERT_TRUE(idx);
  ASSERT_EQ(idx->size(), 4u);
  EXPECT_EQ((*idx)[0], 16u);  // not the ssl-logtools-rs bug: entry i is bytes 8i..8i+8
  EXPECT_EQ((*idx)[3], 71u);

  LogReader r(dir / "i.log");
  LogRecord rec;
  int n = 0;
  while (r.next(rec)) ++n;
  EXPECT_EQ(n, 4) << "the index record is not handed out by default";
  EXPECT_FALSE(r.damaged());
  ASSERT_TRUE(r.seekable());
  r.seek((*idx)[3]);
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.payload, "three-three");
  r.seek((*idx)[1]);
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.payload, "one");
  EXPECT_EQ(rec.offset, 36u);
}

TEST(IoLogFile, AppendIndexToExistingLog) {
  test::TempDir dir;
  {
    LogWriter w(dir / "a.log");
    for (int i = 0; i < 10; ++i) w.write(kT0 + i, 4, std::string(static_cast<std::size_t>(i), 'x'));
    w.commit();
  }
  EXPECT_FALSE(read_index(dir / "a.log"));
  EXPECT_EQ(append_index(dir / "a.log"), 10u);
  auto idx = read_index(dir / "a.log");
  ASSERT_TRUE(idx);
  ASSERT_EQ(idx->size(), 10u);
  EXPECT_EQ((*idx)[1], 16u + 16u);
  EXPECT_THROW(append_index(dir / "a.log"), Error) << "already indexed";
  {
    LogWriter w(dir / "a.log.gz");
    w.write(kT0, 4, "x");
    w.commit();
  }
  EXPECT_THROW(append_index(dir / "a.log.gz"), Error) << "compressed";
  EXPECT_FALSE(read_index(dir / "a.log.gz"));
  test::write_file(dir / "bad.log", log_header() + log_record(kT0, 4, "x") + "zz");
  EXPECT_THROW(append_index(dir / "bad.log"), Error) << "damaged";
}

TEST(IoLogFile, InconsistentIndexTailIsDataError) {
  test::TempDir dir;
  // Claims an index of length 1000 in a file far smaller.
  test::write_file(dir / "lie.log", log_header() + log_record(kT0, 4, "abc") + be64(1000) + "INDEXED");
  EXPECT_THROW(read_index(dir / "lie.log"), DataError);
}

}  // namespace
}  // namespace sslkit
