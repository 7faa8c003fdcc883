#include "io/gzip.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "io/fixture.hpp"

namespace sslkit {
namespace {

std::string gzip_bytes(const std::string& data, int level = 6) {
  auto sink = std::make_unique<StringSink>();
  StringSink* raw = sink.get();
  GzipSink gz(std::move(sink), level);
  gz.write(data);
  gz.commit();
  return raw->data();
}

std::string read_all(ByteSource& src) {
  std::string out;
  char buf[1000];  // small reads exercise the partial-read paths
  while (std::size_t n = src.read(buf, sizeof buf)) out.append(buf, n);
  return out;
}

std::string pseudo_text(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s.push_back(static_cast<char>('a' + rng.below(6)));
  return s;
}

TEST(IoGzip, RoundTripAndZlibCompatible) {
  std::string data = pseudo_text(300000, 1);
  std::string gz = gzip_bytes(data);
  ASSERT_TRUE(is_gzip_magic(gz));
  EXPECT_LT(gz.size(), data.size());
  GzipSource src(std::make_unique<MemorySource>(gz));
  EXPECT_EQ(read_all(src), data);
  // Cross-check with zlib's own one-shot decoder (gzip wrapper via 16+MAX_WBITS).
  z_stream zs{};
  ASSERT_EQ(inflateInit2(&zs, 16 + MAX_WBITS), Z_OK);
  std::string out(data.size() + 10, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(gz.data());
  zs.avail_in = static_cast<uInt>(gz.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(inflate(&zs, Z_FINISH), Z_STREAM_END);
  out.resize(zs.total_out);
  inflateEnd(&zs);
  EXPECT_EQ(out, data);
}

TEST(IoGzip, ConcatenatedMembers) {
  std::string gz = gzip_bytes("first,") + gzip_bytes("second");
  GzipSource src(std::make_unique<MemorySource>(gz));
  EXPECT_EQ(read_all(src), "first,second");
}

TEST(IoGzip, TruncatedTailDeliversPrefixThenNamesOffsets) {
  std::string data = pseudo_text(200000, 2);
  std::string gz = gzip_bytes(data, 1);
  std::string cut = gz.substr(0, gz.size() / 2);
  GzipSource src(std::make_unique<MemorySource>(cut, "cut.gz"));
  std::string got;
  char buf[4096];
  try {
    while (std::size_t n = src.read(buf, sizeof buf)) got.append(buf, n);
    FAIL() << "a truncated gzip stream must be reported";
  } catch (const DataError& e) {
    std::string where = e.where();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    EXPECT_NE(where.find("cut.gz"), std::string::npos) << where;
    EXPECT_NE(where.find("compressed offset " + std::to_string(cut.size())), std::string::npos) << where;
    EXPECT_NE(where.find("uncompressed offset " + std::to_string(got.size())), std::string::npos) << where;
  }
  ASSERT_GT(got.size(), 0u);
  EXPECT_EQ(got, data.substr(0, got.size())) << "every byte before the damage is delivered intact";
  // Almost everything that was compressed before the cut comes out.
  EXPECT_GT(got.size(), data.size() / 3);
}

TEST(IoGzip, CorruptDataIsDataError) {
  std::string gz = gzip_bytes(pseudo_text(50000, 3));
  for (std::size_t i = 20; i < 40; ++i) gz[i] = static_cast<char>(gz[i] ^ 0x5a);
  GzipSource src(std::make_unique<MemorySource>(gz));
  EXPECT_THROW(read_all(src), DataError);
}

TEST(IoGzip, TrailingGarbageIsReportedAfterTheData) {
  std::string gz = gzip_bytes("payload") + "junk";
  GzipSource src(std::make_unique<MemorySource>(gz));
  char buf[64];
  EXPECT_EQ(src.read(buf, sizeof buf), 7u);
  EXPECT_THROW(src.read(buf, sizeof buf), DataError);
}

TEST(IoGzip, DetectionByMagicNotName) {
  test::TempDir dir;
  std::string gz_named_plain = dir / "looks-plain.log";
  std::string plain_named_gz = dir / "looks-gz.log.gz";
  test::write_file(gz_named_plain, gzip_bytes("inside gzip"));
  test::write_file(plain_named_gz, "not compressed");
  auto a = open_input(gz_named_plain);
  EXPECT_EQ(read_all(*a), "inside gzip");
  auto b = open_input(plain_named_gz);
  EXPECT_EQ(read_all(*b), "not compressed");
}

TEST(IoGzip, OutputCompressedByName) {
  test::TempDir dir;
  {
    auto out = open_output(dir / "a.txt.gz");
    out->write("zipped");
    out->commit();
    auto plain = open_output(dir / "b.txt");
    plain->write("plain");
    plain->commit();
  }
  EXPECT_TRUE(is_gzip_magic(test::read_file(dir / "a.txt.gz")));
  EXPECT_EQ(test::read_file(dir / "b.txt"), "plain");
  auto in = open_input(dir / "a.txt.gz");
  EXPECT_EQ(read_all(*in), "zipped");
  EXPECT_THROW(GzipSink(std::make_unique<StringSink>(), 0), UsageError);
}

TEST(IoGzip, SyncFlushMakesDataReadableBeforeTheEnd) {
  auto sink = std::make_unique<StringSink>();
  StringSink* raw = sink.get();
  GzipSink gz(std::move(sink));
  gz.write("early");
  gz.flush();
  GzipSource src(std::make_unique<MemorySource>(raw->data()));
  char buf[16];
  EXPECT_EQ(src.read(buf, sizeof buf), 5u);  // a live reader downstream sees it now
}

}  // namespace
}  // namespace sslkit
