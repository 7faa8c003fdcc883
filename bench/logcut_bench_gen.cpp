// Writes a synthetic SSL log of a given size for scripts/bench-logcut.sh: 4 cameras
// at 60 Hz with 11 v 11 robots and a ball (positions from a seeded random walk, so
// gzip sees realistic entropy), geometry every 3 s per camera, referee at 66 Hz with
// a command cycle (STOP, DIRECT_FREE_*, NORMAL_START, ...).
//   bench_logcut_gen OUT.log SIZE_MB [SEED]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/rng.hpp"
#include "io/log_file.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s OUT.log SIZE_MB [SEED]\n", argv[0]);
    return 2;
  }
  const std::uint64_t target = std::strtoull(argv[2], nullptr, 10) << 20;
  sslkit::Rng rng(argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 7);
  sslkit::LogWriter out(argv[1]);
  const std::int64_t t0 = 1'700'000'000'000'000'000;
  const std::int64_t frame_ns = 16'666'667;  // 60 Hz
  double x[23], y[23];
  for (int i = 0; i < 23; ++i) {
    x[i] = rng.uniform(-6000, 6000);
    y[i] = rng.uniform(-4500, 4500);
  }
  SSL_WrapperPacket geom;
  {
    auto* f = geom.mutable_geometry()->mutable_field();
    f->set_field_length(12000);
    f->set_field_width(9000);
    f->set_goal_width(1800);
    f->set_goal_depth(180);
    f->set_boundary_width(300);
    for (int i = 0; i < 10; ++i) {
      auto* l = f->add_field_lines();
      l->set_name("line" + std::to_string(i));
      l->mutable_p1()->set_x(static_cast<float>(i * 100));
      l->mutable_p1()->set_y(0);
      l->mutable_p2()->set_x(0);
      l->mutable_p2()->set_y(static_cast<float>(i * 100));
      l->set_thickness(10);
    }
  }
  const int commands[] = {1, 8, 2, 1, 9, 2, 1, 4, 2, 1, 16, 8, 2};
  std::uint64_t written = 16, frame = 0, ref_count = 0;
  std::string buf;
  SSL_WrapperPacket w;
  Referee ref;
  while (written < target) {
    const std::int64_t t = t0 + static_cast<std::int64_t>(frame) * frame_ns;
    for (unsigned cam = 0; cam < 4; ++cam) {
      w.Clear();
      auto* d = w.mutable_detection();
      d->set_frame_number(static_cast<std::uint32_t>(frame));
      d->set_t_capture(static_cast<double>(t) * 1e-9);
      d->set_t_sent(static_cast<double>(t) * 1e-9 + 0.002);
      d->set_camera_id(cam);
      for (int i = 0; i < 23; ++i) {
        x[i] += rng.normal(0, 5);
        y[i] += rng.normal(0, 5);
      }
      auto* b = d->add_balls();
      b->set_confidence(0.93f);
      b->set_x(static_cast<float>(x[22]));
      b->set_y(static_cast<float>(y[22]));
      b->set_pixel_x(static_cast<float>(rng.uniform(0, 780)));
      b->set_pixel_y(static_cast<float>(rng.uniform(0, 580)));
      for (int i = 0; i < 22; ++i) {
        auto* r = i < 11 ? d->add_robots_yellow() : d->add_robots_blue();
        r->set_confidence(0.9f);
        r->set_robot_id(static_cast<std::uint32_t>(i % 11));
        r->set_x(static_cast<float>(x[i]));
        r->set_y(static_cast<float>(y[i]));
        r->set_orientation(static_cast<float>(rng.uniform(-3.14, 3.14)));
        r->set_pixel_x(static_cast<float>(rng.uniform(0, 780)));
        r->set_pixel_y(static_cast<float>(rng.uniform(0, 580)));
        r->set_height(150);
      }
      if (frame % 180 == cam) *w.mutable_geometry() = geom.geometry();
      w.SerializeToString(&buf);
      out.write(t + cam * 1'000'000, 4, buf);
      written += 16 + buf.size();
    }
    // Referee at ~66 Hz (every frame, plus one extra every 10th).
    for (int k = 0; k < (frame % 10 == 0 ? 2 : 1); ++k) {
      ref.Clear();
      const std::uint64_t step = frame / 600;  // a new command every 10 s
      ref.set_packet_timestamp(static_cast<std::uint64_t>(t / 1000));
      ref.set_stage(Referee::NORMAL_FIRST_HALF);
      ref.set_command(static_cast<Referee::Command>(commands[step % (sizeof commands / sizeof *commands)]));
      ref.set_command_counter(static_cast<std::uint32_t>(step));
      ref.set_command_timestamp(static_cast<std::uint64_t>(t0 / 1000 + static_cast<std::int64_t>(step) * 10'000'000));
      for (int c = 0; c < 2; ++c) {
        auto* ti = c == 0 ? ref.mutable_yellow() : ref.mutable_blue();
        ti->set_name(c == 0 ? "Yellow Team" : "Blue Team");
        ti->set_score(static_cast<std::uint32_t>(step / 7));
        ti->set_red_cards(0);
        ti->set_yellow_cards(1);
        ti->set_timeouts(4);
        ti->set_timeout_time(300'000'000);
        ti->set_goalkeeper(0);
      }
      ref.SerializeToString(&buf);
      out.write(t + 5'000'000 + k * 7'000'000, 3, buf);
      written += 16 + buf.size();
      ++ref_count;
    }
    ++frame;
  }
  out.commit();
  std::fprintf(stderr, "wrote %s: %llu bytes, %llu frames (%.0f s of play)\n", argv[1],
               static_cast<unsigned long long>(written), static_cast<unsigned long long>(frame),
               static_cast<double>(frame) / 60.0);
  return 0;
}
