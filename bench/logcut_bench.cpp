// Micro-benchmarks of the ssl-logcut engine (the whole-tool bars are in
// scripts/bench-logcut.sh): per-record costs of the wire scans and the cutter.
#include <benchmark/benchmark.h>

#include "logcut/cutter.hpp"
#include "logcut/wire.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"

namespace {
using namespace sslkit::logcut;

std::string vision_packet(unsigned cam) {
  SSL_WrapperPacket w;
  auto* d = w.mutable_detection();
  d->set_frame_number(1);
  d->set_t_capture(1.7e9);
  d->set_t_sent(1.7e9);
  d->set_camera_id(cam);
  for (int i = 0; i < 22; ++i) {
    auto* r = i < 11 ? d->add_robots_yellow() : d->add_robots_blue();
    r->set_confidence(0.9f);
    r->set_robot_id(static_cast<unsigned>(i % 11));
    r->set_x(static_cast<float>(i * 100));
    r->set_y(static_cast<float>(-i * 50));
    r->set_orientation(0.5f);
    r->set_pixel_x(1);
    r->set_pixel_y(2);
  }
  auto* b = d->add_balls();
  b->set_confidence(1);
  b->set_x(10);
  b->set_y(20);
  b->set_pixel_x(0);
  b->set_pixel_y(0);
  return w.SerializeAsString();
}

std::string referee_packet(int command, unsigned counter) {
  Referee m;
  m.set_packet_timestamp(1);
  m.set_stage(Referee::NORMAL_FIRST_HALF);
  m.set_command(static_cast<Referee::Command>(command));
  m.set_command_counter(counter);
  m.set_command_timestamp(1);
  for (auto* t : {m.mutable_yellow(), m.mutable_blue()}) {
    t->set_name("Some Team");
    t->set_score(1);
    t->set_red_cards(0);
    t->set_yellow_cards(0);
    t->set_timeouts(4);
    t->set_timeout_time(300000000);
    t->set_goalkeeper(0);
  }
  return m.SerializeAsString();
}

void BM_ScanVisionTopLevel(benchmark::State& st) {
  std::string p = vision_packet(1);
  for (auto _ : st) benchmark::DoNotOptimize(scan_vision(p, false));
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * p.size()));
}
BENCHMARK(BM_ScanVisionTopLevel);

void BM_ScanVisionDetection(benchmark::State& st) {
  std::string p = vision_packet(1);
  for (auto _ : st) benchmark::DoNotOptimize(scan_vision(p, true));
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * p.size()));
}
BENCHMARK(BM_ScanVisionDetection);

void BM_ScanReferee(benchmark::State& st) {
  std::string p = referee_packet(8, 3);
  for (auto _ : st) benchmark::DoNotOptimize(scan_referee(p));
}
BENCHMARK(BM_ScanReferee);

void BM_ParseRefereeProtobuf(benchmark::State& st) {  // the baseline the scan replaces
  std::string p = referee_packet(8, 3);
  Referee m;
  for (auto _ : st) benchmark::DoNotOptimize(m.ParsePartialFromString(p));
}
BENCHMARK(BM_ParseRefereeProtobuf);

struct NullSink : SegmentSink {
  std::uint64_t n = 0;
  void begin_segment(int) override {}
  void write(const Item&) override { ++n; }
  void end_segment() override {}
};

// Items per second through the cutter: 4 cameras at 60 Hz + referee at 60 Hz,
// a command cut with 1 s look-behind (range(0) = 1) or a plain time cut (0).
void BM_Cutter(benchmark::State& st) {
  std::vector<Item> items;
  const std::int64_t t0 = 1'700'000'000'000'000'000;
  const int cmds[] = {1, 8, 2, 1, 9, 2};
  for (int f = 0; f < 6000; ++f) {
    const std::int64_t t = t0 + f * 16'666'667LL;
    for (unsigned c = 0; c < 4; ++c) {
      Item it;
      it.rec.t_ns = t + c;
      it.rec.type = 4;
      it.set_payload(vision_packet(c));
      items.push_back(it);
    }
    Item r;
    r.rec.t_ns = t + 5;
    r.rec.type = 3;
    r.set_payload(referee_packet(cmds[(f / 600) % 6], static_cast<unsigned>(f / 600)));
    items.push_back(r);
  }
  std::uint64_t bytes = 0;
  for (const auto& i : items) bytes += i.payload().size();
  for (auto _ : st) {
    NullSink sink;
    CutOptions o;
    if (st.range(0)) {
      o.commands = parse_command_list("DIRECT_FREE");
      o.before_ns = 1'000'000'000;
      o.until = parse_command_list("STOP");
    } else {
      o.from = parse_time_spec("+50s");
    }
    Cutter cut(o, sink);
    Item work;
    for (const auto& i : items) {
      work.rec.t_ns = i.rec.t_ns;
      work.rec.type = i.rec.type;
      work.borrow(i.payload());  // as a reader delivers it: a view into its buffer
      cut.push(work);
    }
    cut.finish();
    benchmark::DoNotOptimize(sink.n);
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * items.size()));
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * bytes));
}
BENCHMARK(BM_Cutter)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
