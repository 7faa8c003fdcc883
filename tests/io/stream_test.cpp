#include "io/stream.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "io/fixture.hpp"
#include "io/samples.hpp"

namespace sslkit {
namespace {

struct Sinked {
  std::unique_ptr<StringSink> sink = std::make_unique<StringSink>();
  StringSink* raw = sink.get();
};

std::string encode(const std::vector<Envelope>& envs, StreamFormat f) {
  Sinked s;
  EnvelopeWriter w(std::move(s.sink), f);
  for (const auto& e : envs) w.write(e);
  w.commit();
  return s.raw->data();
}

struct Decoded {
  std::vector<Envelope> envs;
  std::vector<StreamDamage> damage;
  StreamKind kind = StreamKind::kEmpty;
};

Decoded decode(const std::string& bytes, const std::string& name = "mem") {
  Decoded d;
  EnvelopeReaderOptions o;
  o.on_damage = [&d](const StreamDamage& s) { d.damage.push_back(s); };
  EnvelopeReader r(std::make_unique<MemorySource>(bytes, name), o);
  d.kind = r.kind();
  Envelope e;
  while (r.next(e)) d.envs.push_back(e);
  EXPECT_EQ(r.damaged(), !d.damage.empty());
  return d;
}

TEST(IoStream, DetectsKindFromFirstBytes) {
  EXPECT_EQ(detect_kind(""), StreamKind::kEmpty);
  EXPECT_EQ(detect_kind("SSL_LOG_FILE\0\0\0\1"), StreamKind::kLog);
  EXPECT_EQ(detect_kind("{\"t_ns\":\"1\"}"), StreamKind::kJson);
  EXPECT_EQ(detect_kind("{}"), StreamKind::kJson);
  EXPECT_EQ(detect_kind("{ \"a\""), StreamKind::kJson);
  EXPECT_EQ(detect_kind("{\n"), StreamKind::kJson);
  EXPECT_EQ(detect_kind("{\x08\x01"), StreamKind::kPb);  // 123-byte message starting with field 1
  EXPECT_EQ(detect_kind(std::string("\x05\x08\x01\x10\x02", 5)), StreamKind::kPb);
}

TEST(IoStream, BinaryNeverLooksLikeJson) {
  // Every sample envelope, padded to a 123-byte body so the length prefix is '{'.
  for (auto e : test::sample_envelopes()) {
    std::string body;
    for (int pad = 0; pad < 200; ++pad) {
      e.set_source(std::string(static_cast<std::size_t>(pad), 's'));
      e.SerializePartialToString(&body);
      if (body.size() == 123) break;
    }
    if (body.size() != 123) continue;
    Sinked s;
    EnvelopeWriter w(std::move(s.sink), StreamFormat::kPb);
    w.write(e);
    ASSERT_EQ(s.raw->data()[0], '{');
    EXPECT_EQ(detect_kind(s.raw->data()), StreamKind::kPb) << test::hex(s.raw->data().substr(0, 4));
  }
}

TEST(IoStream, JsonUsesProtoFieldNamesOneLinePerEnvelope) {
  auto envs = test::sample_envelopes();
  std::string json = encode(envs, StreamFormat::kJson);
  EXPECT_EQ(std::count(json.begin(), json.end(), '\n'), static_cast<long>(envs.size()));
  EXPECT_NE(json.find("\"robots_blue\""), std::string::npos);  // not robotsBlue
  EXPECT_NE(json.find("\"stage_time_left\":\"-1500000\""), std::string::npos);
  EXPECT_NE(json.find("\"command\":\"DIRECT_FREE_YELLOW\""), std::string::npos);
  EXPECT_EQ(json.substr(0, 2), "{\"");
}

TEST(IoStream, JsonAndBinaryConvertLosslessly) {
  auto envs = test::sample_envelopes();
  std::string json = encode(envs, StreamFormat::kJson);
  std::string pb = encode(envs, StreamFormat::kPb);
  Decoded from_json = decode(json);
  Decoded from_pb = decode(pb);
  EXPECT_EQ(from_json.kind, StreamKind::kJson);
  EXPECT_EQ(from_pb.kind, StreamKind::kPb);
  ASSERT_EQ(from_json.envs.size(), envs.size());
  ASSERT_EQ(from_pb.envs.size(), envs.size());
  EXPECT_TRUE(from_json.damage.empty());
  EXPECT_TRUE(from_pb.damage.empty());
  // JSON -> pb -> JSON and pb -> JSON -> pb: identical bytes.
  std::string pb2 = encode(from_json.envs, StreamFormat::kPb);
  EXPECT_EQ(pb2, pb);
  std::string json2 = encode(decode(pb2).envs, StreamFormat::kJson);
  EXPECT_EQ(json2, json);
  std::string json3 = encode(from_pb.envs, StreamFormat::kJson);
  EXPECT_EQ(json3, json);
  EXPECT_EQ(encode(decode(json3).envs, StreamFormat::kPb), pb);
  // And each envelope is the same message it started as.
  for (std::size_t i = 0; i < envs.size(); ++i)
    EXPECT_EQ(from_json.envs[i].SerializePartialAsString(), envs[i].SerializePartialAsString()) << i;
}

TEST(IoStream, PartialOfficialMessagesSurviveJson) {
  // A tracked packet without its required uuid: partial data is carried, not rejected.
  Envelope e;
  e.mutable_tracked()->mutable_tracked_frame()->set_frame_number(5);
  std::string json = envelope_to_json(e);
  Envelope back;
  std::string err;
  ASSERT_TRUE(envelope_from_json(json, back, &err)) << err;
  EXPECT_EQ(back.tracked().tracked_frame().frame_number(), 5u);
}

TEST(IoStream, BadJsonLinesAreReportedWithLineNumberAndSkipped) {
  auto envs = test::sample_envelopes();
  std::string good0 = envelope_to_json(envs[0]);
  std::string good1 = envelope_to_json(envs[2]);
  std::string text = good0 + "\n" + "\n" + "{\"t_ns\": \"12\", \"no_such_field\": 1}\n" + "{not json\n" + good1 +
                     "\r\n" + "   \n" + good0;  // CRLF, blank line, last line without newline
  Decoded d = decode(text, "in.jsonl");
  ASSERT_EQ(d.envs.size(), 3u);
  EXPECT_TRUE(d.envs[1].has_referee());
  ASSERT_EQ(d.damage.size(), 2u);
  EXPECT_EQ(d.damage[0].line, 3u);
  EXPECT_EQ(d.damage[0].offset, good0.size() + 2);
  EXPECT_NE(d.damage[0].what.find("no_such_field"), std::string::npos) << d.damage[0].what;
  EXPECT_EQ(d.damage[1].line, 4u);
  EXPECT_EQ(d.damage[1].where(), "in.jsonl: line 4");
}

TEST(IoStream, OverlongJsonLineIsSkipped) {
  std::string good = envelope_to_json(test::sample_envelopes()[0]);
  std::string text = good + "\n{\"source\":\"" + std::string(5000, 'x') + "\"}\n" + good + "\n";
  Decoded d;
  EnvelopeReaderOptions o;
  o.max_line = 1000;
  o.on_damage = [&d](const StreamDamage& s) { d.damage.push_back(s); };
  EnvelopeReader r(std::make_unique<MemorySource>(text), o);
  Envelope e;
  while (r.next(e)) d.envs.push_back(e);
  EXPECT_EQ(d.envs.size(), 2u);
  ASSERT_EQ(d.damage.size(), 1u);
  EXPECT_EQ(d.damage[0].line, 2u);
}

TEST(IoStream, BinaryDamage) {
  auto envs = test::sample_envelopes();
  std::string one = encode({envs[0]}, StreamFormat::kPb);
  // A frame whose body is not an envelope (field 1 with wire type 7 is invalid): skipped.
  std::string bad = std::string("\x02\x0f\x00", 3);
  Decoded d = decode(one + bad + one);
  EXPECT_EQ(d.envs.size(), 2u);
  ASSERT_EQ(d.damage.size(), 1u);
  EXPECT_EQ(d.damage[0].offset, one.size());
  // An absurd length: reported, reading stops (framing lost), nothing allocated.
  Decoded d2 = decode(one + test::unhex("ff ff ff ff 0f") + one);
  EXPECT_EQ(d2.envs.size(), 1u);
  ASSERT_EQ(d2.damage.size(), 1u);
  EXPECT_NE(d2.damage[0].what.find("exceeds the cap"), std::string::npos);
  // Truncated last message.
  Decoded d3 = decode(one + one.substr(0, one.size() - 3));
  EXPECT_EQ(d3.envs.size(), 1u);
  ASSERT_EQ(d3.damage.size(), 1u);
  EXPECT_NE(d3.damage[0].what.find("truncated"), std::string::npos);
}

TEST(IoStream, LogRecordsBecomeEnvelopes) {
  auto envs = test::sample_envelopes();
  std::string vision = envs[0].vision().SerializePartialAsString();
  std::string referee = envs[2].referee().SerializePartialAsString();
  std::string tracked = envs[3].tracked().SerializePartialAsString();
  std::string legacy = envs[8].vision_legacy().SerializePartialAsString();
  std::string bytes = test::log_header() + test::log_record(100, 4, vision) + test::log_record(101, 3, referee) +
                      test::log_record(102, 5, tracked) + test::log_record(103, 2, legacy) +
                      test::log_record(104, 9, "opaque") +          // unknown type
                      test::log_record(105, 3, "\x08\x01") +        // Referee missing required fields
                      test::log_record(106, 4, "\xff\xff\xff");     // not a protobuf at all
  Decoded d = decode(bytes, "x.log");
  EXPECT_EQ(d.kind, StreamKind::kLog);
  ASSERT_EQ(d.envs.size(), 7u);
  EXPECT_TRUE(d.envs[0].has_vision());
  EXPECT_EQ(d.envs[0].vision().detection().frame_number(), 4711u);
  EXPECT_EQ(d.envs[0].t_ns(), 100);
  EXPECT_EQ(d.envs[0].source(), "log:x.log");
  EXPECT_TRUE(d.envs[1].has_referee());
  EXPECT_EQ(d.envs[1].referee().stage_time_left(), -1500000);
  EXPECT_TRUE(d.envs[2].has_tracked());
  EXPECT_TRUE(d.envs[3].has_vision_legacy());
  for (int i = 4; i < 7; ++i) EXPECT_TRUE(d.envs[static_cast<std::size_t>(i)].has_raw()) << i;
  EXPECT_EQ(d.envs[4].raw().log_type(), 9);
  EXPECT_EQ(d.envs[4].raw().data(), "opaque");
  EXPECT_EQ(d.envs[5].raw().log_type(), 3);
  // And back: payload bytes identical for every loggable kind.
  const std::vector<std::pair<int, std::string>> want = {
      {4, vision}, {3, referee}, {5, tracked}, {2, legacy}, {9, "opaque"}, {3, "\x08\x01"}, {4, "\xff\xff\xff"}};
  for (std::size_t i = 0; i < want.size(); ++i) {
    LogRecord rec;
    ASSERT_TRUE(envelope_to_log_record(d.envs[i], rec)) << i;
    EXPECT_EQ(rec.type, want[i].first) << i;
    EXPECT_EQ(rec.payload, want[i].second) << i;
    EXPECT_EQ(rec.t_ns, static_cast<std::int64_t>(100 + i));
  }
  LogRecord rec;
  std::string why;
  EXPECT_FALSE(envelope_to_log_record(envs[4], rec, &why));  // world state
  EXPECT_NE(why.find("'world'"), std::string::npos) << why;
}

TEST(IoStream, GzippedStreamsAreDetectedInside) {
  test::TempDir dir;
  auto envs = test::sample_envelopes();
  for (auto f : {StreamFormat::kJson, StreamFormat::kPb}) {
    std::string path = dir / (std::string("s.") + format_name(f) + ".gz");
    {
      EnvelopeWriter w(path, f);
      for (const auto& e : envs) w.write(e);
      w.commit();
    }
    EXPECT_TRUE(is_gzip_magic(test::read_file(path)));
    EnvelopeReader r(path);
    EXPECT_EQ(r.kind(), f == StreamFormat::kJson ? StreamKind::kJson : StreamKind::kPb);
    Envelope e;
    std::size_t n = 0;
    while (r.next(e)) ++n;
    EXPECT_EQ(n, envs.size());
  }
}

TEST(IoStream, RealGrsimLogAsEnvelopes) {
  std::string path = "/work/shared/data/grsim/grsim-static.log.gz";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "real grSim log not available: " << path;
  EnvelopeReader r(path);
  Envelope e;
  std::size_t n = 0, vision = 0;
  while (r.next(e)) {
    ++n;
    vision += e.has_vision();
  }
  EXPECT_GT(n, 600u);
  EXPECT_EQ(vision, n);
  EXPECT_FALSE(r.damaged());
}

TEST(IoStream, ParseFormat) {
  EXPECT_EQ(parse_format("json"), StreamFormat::kJson);
  EXPECT_EQ(parse_format("pb"), StreamFormat::kPb);
  EXPECT_THROW(parse_format("xml"), UsageError);
}

}  // namespace
}  // namespace sslkit
