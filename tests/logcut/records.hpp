#pragma once
// Builders for synthetic log records (tests only).
#include <algorithm>
#include <string>
#include <vector>

#include "logcut/cutter.hpp"
#include "logcut/item.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"

namespace sslkit::logcut::test {

constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;  // log start [ns]
constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kS = 1'000'000'000;

inline Item make_item(std::int64_t t, int type, std::string payload) {
  Item it;
  it.rec.t_ns = t;
  it.rec.type = type;
  it.set_payload(payload);
  return it;
}

// Hands items out the way a log reader does: the payload is borrowed from one
// buffer that is scribbled over once the consumer is done with it and reused for
// the next item. A consumer that keeps a borrow instead of a copy sees garbage.
class Lender {
 public:
  void lend(const Item& from, Item& out) {
    scribble();
    buf_.assign(from.payload());
    out.rec.t_ns = from.rec.t_ns;
    out.rec.type = from.rec.type;
    out.rec.offset = from.rec.offset;
    out.input = from.input;
    out.seq = from.seq;
    out.env = from.env;
    out.borrow(buf_);
  }
  const Item& lend(const Item& from) {
    lend(from, item_);
    return item_;
  }
  void scribble() { std::fill(buf_.begin(), buf_.end(), '\xA5'); }

 private:
  std::string buf_;
  Item item_;
};

struct Ref {
  int stage = Referee::NORMAL_FIRST_HALF;
  int command = Referee::HALT;
  unsigned counter = 0;
  std::string yellow = "Yellows", blue = "Blues";
  unsigned yellow_score = 0, blue_score = 0;
};

inline std::string referee_payload(std::int64_t t, const Ref& r) {
  Referee m;
  m.set_packet_timestamp(static_cast<std::uint64_t>(t / 1000));
  m.set_stage(static_cast<Referee::Stage>(r.stage));
  m.set_command(static_cast<Referee::Command>(r.command));
  m.set_command_counter(r.counter);
  m.set_command_timestamp(static_cast<std::uint64_t>(t / 1000));
  for (int k = 0; k < 2; ++k) {
    Referee::TeamInfo* ti = k == 0 ? m.mutable_yellow() : m.mutable_blue();
    ti->set_name(k == 0 ? r.yellow : r.blue);
    ti->set_score(k == 0 ? r.yellow_score : r.blue_score);
    ti->set_red_cards(0);
    ti->set_yellow_cards(0);
    ti->set_timeouts(4);
    ti->set_timeout_time(300000000);
    ti->set_goalkeeper(0);
  }
  return m.SerializeAsString();
}

inline Item referee(std::int64_t t, const Ref& r) { return make_item(t, 3, referee_payload(t, r)); }

inline std::string vision_payload(std::int64_t t, unsigned camera, bool ball = true, double bx = 1000,
                                  double by = -500, unsigned frame = 0) {
  SSL_WrapperPacket w;
  auto* d = w.mutable_detection();
  d->set_frame_number(frame);
  d->set_t_capture(static_cast<double>(t) * 1e-9);
  d->set_t_sent(static_cast<double>(t) * 1e-9);
  d->set_camera_id(camera);
  if (ball) {
    auto* b = d->add_balls();
    b->set_confidence(0.9f);
    b->set_x(static_cast<float>(bx));
    b->set_y(static_cast<float>(by));
    b->set_pixel_x(0);
    b->set_pixel_y(0);
  }
  auto* r = d->add_robots_blue();
  r->set_confidence(1);
  r->set_robot_id(3);
  r->set_x(100);
  r->set_y(200);
  r->set_pixel_x(0);
  r->set_pixel_y(0);
  return w.SerializeAsString();
}

inline Item vision(std::int64_t t, unsigned camera, bool ball = true, double bx = 1000, double by = -500) {
  return make_item(t, 4, vision_payload(t, camera, ball, bx, by));
}

inline std::string geometry_payload(float length_mm = 12000) {
  SSL_WrapperPacket w;
  auto* f = w.mutable_geometry()->mutable_field();
  f->set_field_length(static_cast<std::int32_t>(length_mm));
  f->set_field_width(9000);
  f->set_goal_width(1800);
  f->set_goal_depth(180);
  f->set_boundary_width(300);
  return w.SerializeAsString();
}

inline Item geometry(std::int64_t t, float length_mm = 12000) {
  return make_item(t, 4, geometry_payload(length_mm));
}

// Collects what a cutter writes, segment by segment.
struct Collect : SegmentSink {
  std::vector<std::vector<LogRecord>> segments;
  bool open = false;
  void begin_segment(int number) override {
    EXPECT_FALSE(open);
    EXPECT_EQ(number, static_cast<int>(segments.size()) + 1);
    segments.emplace_back();
    open = true;
  }
  void write(const Item& item) override {
    EXPECT_TRUE(open);
    segments.back().push_back(item.record());
  }
  void end_segment() override {
    EXPECT_TRUE(open);
    open = false;
  }
  std::vector<LogRecord> all() const {
    std::vector<LogRecord> out;
    for (const auto& s : segments) out.insert(out.end(), s.begin(), s.end());
    return out;
  }
};

// Runs a cutter over items (lent as a reader lends them) and returns what it wrote.
inline Collect run_cut(const std::vector<Item>& items, CutOptions opts) {
  Collect c;
  Cutter cut(std::move(opts), c);
  Lender lender;
  for (const auto& i : items) {
    cut.push(lender.lend(i));
    if (cut.done()) break;
  }
  cut.finish();
  EXPECT_FALSE(c.open);
  return c;
}

}  // namespace sslkit::logcut::test
