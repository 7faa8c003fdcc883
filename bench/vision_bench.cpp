// ssl-vision-fuse speed: camera frames per second through the whole filter
// (conversion, clocks, re-sorting, robots, ball, kicks) plus one world snapshot
// per frame, on scenario data from lib/sim (11 v 11, 8 cameras at 75 Hz, noise
// 1.5 mm, 5 % missed balls, 2 % missed robots). Bars: >= 50 000 frames/s on one
// core, p99 per frame <= 100 us. Baseline side by side: the boundary conversion
// alone (protobuf -> SI), the floor any filter pays.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "sim/scenario.hpp"
#include "ssl_vision_wrapper.pb.h"
#include "sslkit.pb.h"
#include "vision/detection.hpp"
#include "vision/vision_filter.hpp"
#include "vision/world_builder.hpp"

namespace {

using namespace sslkit;

struct Data {
  std::vector<SSL_WrapperPacket> packets;
  std::vector<double> t_receive;
  std::uint64_t frames = 0;
};

const Data& data() {
  static const Data data_ = [] {
    Data d;
    sim::GenerateOptions o;
    o.scenarios = {"moving", "flat-kicks", "chips"};
    o.seed = 5;
    o.duration = 12;
    o.robots_per_team = 11;
    o.truth_rate = 0;
    o.camera.count = 8;
    o.camera.sigma_ball = o.camera.sigma_robot = 0.0015;
    o.camera.miss_ball = 0.05;
    o.camera.miss_robot = 0.02;
    sim::ScenarioSink sink;
    sink.log = [&](std::int64_t t_ns, int type, const std::string& payload) {
      if (type != 4) return;
      SSL_WrapperPacket p;
      if (!p.ParseFromString(payload)) return;
      d.frames += p.has_detection();
      d.packets.push_back(std::move(p));
      d.t_receive.push_back(static_cast<double>(t_ns) * 1e-9);
    };
    sim::generate(o, sink);
    return d;
  }();
  return data_;
}

// The whole filter and a world state per camera frame.
void BM_FuseFrames(benchmark::State& state) {
  const Data& d = data();
  std::vector<double> per_frame;
  per_frame.reserve(d.packets.size());
  WorldState w;
  for (auto _ : state) {
    vision::VisionFilter vf;
    per_frame.clear();
    for (std::size_t i = 0; i < d.packets.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      if (vf.push(d.packets[i], d.t_receive[i]) > 0) {
        const vision::Snapshot& s = vf.snapshot(vf.newest_capture());
        vision::build_world_state(s, vf.field(), vf.model(), {}, &w);
      }
      const auto t1 = std::chrono::steady_clock::now();
      if (d.packets[i].has_detection()) per_frame.push_back(std::chrono::duration<double>(t1 - t0).count());
    }
    vf.flush();
    benchmark::DoNotOptimize(w);
  }
  std::sort(per_frame.begin(), per_frame.end());
  const auto q = [&](double f) { return per_frame[static_cast<std::size_t>(f * static_cast<double>(per_frame.size() - 1))] * 1e6; };
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(d.frames * state.iterations()), benchmark::Counter::kIsRate);
  state.counters["p50_us"] = q(0.5);
  state.counters["p99_us"] = q(0.99);
  state.counters["max_us"] = q(1.0);
  state.counters["frames"] = static_cast<double>(d.frames);
}
BENCHMARK(BM_FuseFrames)->Unit(benchmark::kMillisecond);

// Baseline: only the mm -> m conversion of every frame.
void BM_ConvertFramesOnly(benchmark::State& state) {
  const Data& d = data();
  vision::CameraFrame f;
  for (auto _ : state) {
    for (std::size_t i = 0; i < d.packets.size(); ++i)
      if (d.packets[i].has_detection()) vision::frame_from_proto(d.packets[i].detection(), d.t_receive[i], &f);
    benchmark::DoNotOptimize(f);
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(d.frames * state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ConvertFramesOnly)->Unit(benchmark::kMillisecond);

}  // namespace
