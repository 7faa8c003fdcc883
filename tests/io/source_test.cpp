#include "io/source.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/error.hpp"
#include "core/time.hpp"
#include "grSim_Robotstatus.pb.h"
#include "io/fixture.hpp"
#include "io/samples.hpp"
#include "io/udp.hpp"

namespace sslkit {
namespace {

SinkOptions pb_sink() {
  SinkOptions o;
  o.format = StreamFormat::kPb;
  return o;
}
SourceOptions expecting(DatagramKind k) {
  SourceOptions o;
  o.kind = k;
  return o;
}

int test_port(int slot) { return 45000 + (getpid() % 1000) * 4 + slot; }

TEST(IoSource, FileSourceDetectsAndEnds) {
  test::TempDir dir;
  auto envs = test::sample_envelopes();
  {
    auto sink = MessageSink::open(dir / "s.pb", pb_sink());
    for (const auto& e : envs) sink->write(e);
    sink->commit();
  }
  auto src = MessageSource::open(dir / "s.pb");
  EXPECT_TRUE(src->ready());
  Envelope e;
  std::size_t n = 0;
  while (src->next(e, 0) == MessageSource::Status::kMessage) ++n;
  EXPECT_EQ(n, envs.size());
  EXPECT_TRUE(src->ended());
  EXPECT_FALSE(src->damaged());
  std::vector<MessageSource*> all{src.get()};
  EXPECT_EQ(poll_sources(all, 10), kAllEnded);
}

TEST(IoSource, LogSinkWritesLoggablePayloadsAndSkipsTheRest) {
  test::TempDir dir;
  auto envs = test::sample_envelopes();
  testing::internal::CaptureStderr();
  {
    auto sink = MessageSink::open(dir / "out.log.gz", {});
    for (const auto& e : envs) sink->write(e);
    EXPECT_EQ(sink->count(), 6u);    // 2 vision, referee, tracked, legacy, raw
    EXPECT_EQ(sink->skipped(), 6u);  // world, plan, commands, feedback, truth, empty
    sink->commit();
  }
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("'world' envelope has no SSL log message type"), std::string::npos) << err;
  LogReader r(dir / "out.log.gz");
  LogRecord rec;
  std::vector<int> types;
  while (r.next(rec)) types.push_back(rec.type);
  EXPECT_EQ(types, (std::vector<int>{4, 4, 3, 5, 2, 5}));
}

TEST(IoSource, SinkFormatFromNameUnlessGiven) {
  test::TempDir dir;
  auto envs = test::sample_envelopes();
  for (const char* name : {"a.pb", "b.jsonl", "c.pb.gz", "d.out"}) {
    auto sink = MessageSink::open(dir / name);
    sink->write(envs[0]);
    sink->commit();
  }
  auto forced = MessageSink::open(dir / "e.pb", SinkOptions{StreamFormat::kJson, {}, {}});
  forced->write(envs[0]);
  forced->commit();
  auto kind_of = [&](const char* name) { return EnvelopeReader(dir / name).kind(); };
  EXPECT_EQ(kind_of("a.pb"), StreamKind::kPb);
  EXPECT_EQ(kind_of("b.jsonl"), StreamKind::kJson);
  EXPECT_EQ(kind_of("c.pb.gz"), StreamKind::kPb);
  EXPECT_EQ(kind_of("d.out"), StreamKind::kJson);
  EXPECT_EQ(kind_of("e.pb"), StreamKind::kJson) << "an explicit --format wins over the name";
}

TEST(IoSource, RejectsEndpointsThatAreNotMessageStreams) {
  EXPECT_THROW(MessageSource::open("serial:/dev/ttyACM0"), UsageError);
  EXPECT_THROW(MessageSource::open("grsim://127.0.0.1:20011"), UsageError);
  EXPECT_THROW(MessageSink::open("simctl://127.0.0.1"), UsageError);
  EXPECT_THROW(MessageSource::open("/no/such/file.log"), Error);
}

TEST(IoSource, UdpVisionSourceSkipsGarbage) {
  std::string uri = "udp://127.0.0.1:" + std::to_string(test_port(0));
  auto src = MessageSource::open(uri, expecting(DatagramKind::kVision));
  UdpSender tx(parse_endpoint(uri));
  auto envs = test::sample_envelopes();
  testing::internal::CaptureStderr();
  tx.send("\xff\xff garbage");
  tx.send(envs[0].vision().SerializeAsString());
  Envelope e;
  std::int64_t before = now_ns();
  ASSERT_EQ(src->next(e, 2000), MessageSource::Status::kMessage);
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("garbage datagram skipped"), std::string::npos) << err;
  EXPECT_NE(err.find(uri), std::string::npos) << err;
  EXPECT_TRUE(e.has_vision());
  EXPECT_EQ(e.vision().detection().frame_number(), 4711u);
  EXPECT_EQ(e.source(), uri);
  EXPECT_GE(e.t_ns(), before);
  EXPECT_TRUE(src->damaged());
  EXPECT_EQ(src->next(e, 10), MessageSource::Status::kTimeout);
}

TEST(IoSource, UdpSinkToSourceAndPollingTwoSources) {
  std::string uri_a = "udp://127.0.0.1:" + std::to_string(test_port(1));
  std::string uri_b = "udp://127.0.0.1:" + std::to_string(test_port(2));
  auto a = MessageSource::open(uri_a, expecting(DatagramKind::kReferee));
  auto b = MessageSource::open(uri_b);  // envelopes
  std::vector<MessageSource*> srcs{a.get(), b.get()};
  EXPECT_EQ(poll_sources(srcs, 10), -1) << "nothing sent yet: timeout";
  auto envs = test::sample_envelopes();
  auto sink_b = MessageSink::open(uri_b);
  sink_b->write(envs[4]);  // world state: our own kind, sent as a whole envelope
  ASSERT_EQ(poll_sources(srcs, 1000), 1);
  Envelope e;
  ASSERT_EQ(b->next(e, 0), MessageSource::Status::kMessage);
  EXPECT_EQ(e.SerializeAsString(), envs[4].SerializeAsString()) << "producer's time and source kept";
  auto sink_a = MessageSink::open(uri_a);
  sink_a->write(envs[2]);  // referee: sent as the official Referee datagram
  ASSERT_EQ(poll_sources(srcs, 1000), 0);
  ASSERT_EQ(a->next(e, 0), MessageSource::Status::kMessage);
  EXPECT_EQ(e.referee().SerializeAsString(), envs[2].referee().SerializeAsString());
  EXPECT_EQ(e.source(), uri_a);
}

TEST(IoSource, DatagramDecoders) {
  Envelope e;
  std::string err;
  EXPECT_FALSE(decode_datagram(DatagramKind::kVision, "", e, &err));
  EXPECT_EQ(err, "empty datagram");
  EXPECT_FALSE(decode_datagram(DatagramKind::kReferee, "\x08\x01", e, &err)) << "required fields missing";
  Robots_Status st;
  auto* r = st.add_robots_status();
  r->set_robot_id(4);
  r->set_infrared(true);
  r->set_flat_kick(false);
  r->set_chip_kick(false);
  ASSERT_TRUE(decode_datagram(DatagramKind::kGrsimStatus, st.SerializeAsString(), e, &err, YELLOW)) << err;
  ASSERT_EQ(e.feedback().feedback_size(), 1);
  EXPECT_EQ(e.feedback().feedback(0).id(), 4u);
  EXPECT_EQ(e.feedback().feedback(0).team(), YELLOW);
  EXPECT_TRUE(e.feedback().feedback(0).ball_in_barrier());
  r->set_robot_id(-1);
  EXPECT_FALSE(decode_datagram(DatagramKind::kGrsimStatus, st.SerializeAsString(), e, &err));
  EXPECT_EQ(parse_datagram_kind("tracked"), DatagramKind::kTracked);
  EXPECT_THROW(parse_datagram_kind("video"), UsageError);
  auto envs = test::sample_envelopes();
  EXPECT_EQ(encode_datagram(envs[3]), envs[3].tracked().SerializeAsString());
  EXPECT_EQ(encode_datagram(envs[10]), envs[10].raw().data());
}

}  // namespace
}  // namespace sslkit
