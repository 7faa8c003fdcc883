// Sender engine with a fake clock: rate, immediate send of fresh commands, timeout, stop.
#include "radio/sender.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sslkit.pb.h"

namespace sslkit::radio {
namespace {

constexpr std::int64_t kMs = 1'000'000;

sslkit::RobotCommands commands(std::initializer_list<std::pair<unsigned, float>> id_vx,
                               ::Team team = ::BLUE) {
  sslkit::RobotCommands m;
  m.set_team(team);
  for (auto [id, vx] : id_vx) {
    auto* c = m.add_commands();
    c->set_id(id);
    c->set_vel_forward(vx);
    c->set_vel_left(-0.25f);
    c->set_vel_angular(0.5f);
    c->set_kick(sslkit::KICK_CHIP);
    c->set_kick_speed(3.5f);
    c->set_dribbler(0.5f);
  }
  return m;
}

// Runs the sender from t0 to t1 in 0.1 ms steps (the fake clock) and collects the cycles.
std::vector<Cycle> run(Sender& s, std::int64_t t0, std::int64_t t1) {
  std::vector<Cycle> out;
  for (std::int64_t t = t0; t < t1; t += kMs / 10)
    if (const Cycle* c = s.poll(t)) out.push_back(*c);
  return out;
}

TEST(RadioSender, NothingToSendBeforeTheFirstCommand) {
  Sender s({});
  EXPECT_EQ(s.poll(0), nullptr);
  EXPECT_EQ(s.poll(1'000 * kMs), nullptr);
  EXPECT_EQ(s.next_due_ns(), INT64_MAX);
}

TEST(RadioSender, FirstCommandGoesOutAtOnceThenRepeatsAtTheRate) {
  Sender s({.rate_hz = 60, .timeout_ns = 10'000 * kMs});
  ASSERT_EQ(s.update(commands({{3, 1.0f}}), 7 * kMs), 1u);
  const Cycle* c = s.poll(7 * kMs);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->seq, 0u);
  ASSERT_EQ(c->count, 1u);
  EXPECT_EQ(c->robots[0].sp.id, 3);
  EXPECT_FLOAT_EQ(c->robots[0].sp.vel_forward, 1.0f);
  EXPECT_EQ(c->robots[0].flags, kFlagFeedback);
  // Repeats of the same command, every 1/60 s, for one second.
  const auto cycles = run(s, 7 * kMs + 1, 1008 * kMs);
  ASSERT_EQ(cycles.size(), 60u);
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    EXPECT_EQ(cycles[i].seq, i + 1);
    EXPECT_NEAR(static_cast<double>(cycles[i].t_ns - 7 * kMs), static_cast<double>(i + 1) * 1e9 / 60, 0.2e6);
    EXPECT_FLOAT_EQ(cycles[i].robots[0].sp.vel_forward, 1.0f);
    EXPECT_EQ(cycles[i].robots[0].sp.kick, Kick::Chip);
  }
}

TEST(RadioSender, FreshCommandsGoOutAtOnceButNotSoonerThanMinGap) {
  Sender s({.rate_hz = 60, .timeout_ns = 10'000 * kMs, .min_gap_ns = 5 * kMs});
  s.update(commands({{1, 1.0f}}), 0);
  ASSERT_NE(s.poll(0), nullptr);
  s.update(commands({{1, 2.0f}}), 2 * kMs);
  EXPECT_EQ(s.next_due_ns(), 5 * kMs);
  EXPECT_EQ(s.poll(4 * kMs), nullptr);
  const Cycle* c = s.poll(5 * kMs);
  ASSERT_NE(c, nullptr);
  EXPECT_FLOAT_EQ(c->robots[0].sp.vel_forward, 2.0f);
  // Long after the gap a fresh command goes out at the same instant.
  s.update(commands({{1, 3.0f}}), 12 * kMs);
  c = s.poll(12 * kMs);
  ASSERT_NE(c, nullptr);
  EXPECT_FLOAT_EQ(c->robots[0].sp.vel_forward, 3.0f);
  // ... and the fixed-rate period restarts from there.
  EXPECT_EQ(s.next_due_ns(), 12 * kMs + s.period_ns());
}

TEST(RadioSender, StaleCommandBecomesZeroVelocityWithTimeoutFlag) {
  Sender s({.rate_hz = 100, .timeout_ns = 100 * kMs});
  auto m = commands({{2, 1.5f}, {5, -1.0f}});
  m.mutable_commands(0)->set_charge(true);
  s.update(m, 0);
  const auto cycles = run(s, 0, 300 * kMs);
  ASSERT_GE(cycles.size(), 29u);
  int live = 0, zeroed = 0;
  for (const Cycle& c : cycles) {
    ASSERT_EQ(c.count, 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      const OutCommand& o = c.robots[i];
      if (c.t_ns <= 100 * kMs) {
        EXPECT_EQ(o.flags & kFlagTimeout, 0) << c.t_ns;
        EXPECT_NE(o.sp.vel_forward, 0.0f);
        ++live;
      } else {
        EXPECT_TRUE(o.flags & kFlagTimeout) << c.t_ns;
        EXPECT_EQ(o.sp.vel_forward, 0.0f);
        EXPECT_EQ(o.sp.vel_left, 0.0f);
        EXPECT_EQ(o.sp.vel_angular, 0.0f);
        EXPECT_EQ(o.sp.kick, Kick::None);
        EXPECT_EQ(o.sp.dribbler, 0.0f);
        EXPECT_TRUE(o.sp.charge);  // charging stays as commanded
        ++zeroed;
      }
    }
  }
  EXPECT_EQ(live, 2 * 11);  // t = 0, 10, ..., 100 ms
  EXPECT_GT(zeroed, 0);
  // A new command for one robot revives only that robot.
  s.update(commands({{5, 0.7f}}), 300 * kMs);
  const Cycle* c = s.poll(305 * kMs);
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->robots[0].flags & kFlagTimeout);
  EXPECT_FALSE(c->robots[1].flags & kFlagTimeout);
  EXPECT_FLOAT_EQ(c->robots[1].sp.vel_forward, 0.7f);
}

TEST(RadioSender, StopCycleZeroesEverythingForEveryRobotSeen) {
  Sender s({});
  s.update(commands({{0, 1.0f}, {15, 2.0f}, {7, 3.0f}}), 0);
  const Cycle& c = s.stop_cycle(1 * kMs);
  EXPECT_TRUE(c.stop);
  ASSERT_EQ(c.count, 3u);
  EXPECT_EQ(c.robots[0].sp.id, 0);  // ascending ids
  EXPECT_EQ(c.robots[1].sp.id, 7);
  EXPECT_EQ(c.robots[2].sp.id, 15);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(c.robots[i].flags & kFlagStop);
    EXPECT_EQ(c.robots[i].sp.vel_forward, 0.0f);
    EXPECT_EQ(c.robots[i].sp.kick, Kick::None);
    EXPECT_FALSE(c.robots[i].sp.charge);
  }
}

TEST(RadioSender, OtherTeamAndBadIdsAreIgnored) {
  Sender s({.yellow = true});
  EXPECT_EQ(s.update(commands({{1, 1.0f}}, ::BLUE), 0), 0u);
  EXPECT_EQ(s.ignored_other_team(), 1u);
  EXPECT_EQ(s.update(commands({{16, 1.0f}, {2, 1.0f}}, ::YELLOW), 0), 1u);
  EXPECT_EQ(s.ignored_bad_id(), 1u);
  auto no_team = commands({{3, 1.0f}});
  no_team.clear_team();
  EXPECT_EQ(s.update(no_team, 0), 1u);
  EXPECT_EQ(s.robots(), 2u);
  const Cycle* c = s.poll(0);
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->yellow);
}

TEST(RadioSender, RateIsClampedTo200Hz) {
  Sender fast({.rate_hz = 1000});
  EXPECT_EQ(fast.period_ns(), 5 * kMs);
  Sender slow({.rate_hz = 0});
  EXPECT_EQ(slow.period_ns(), 1000 * kMs);
}

TEST(RadioSender, ProtoDefaultsAndBadNumbers) {
  sslkit::RobotCommand in;
  Setpoint sp;
  EXPECT_FALSE(setpoint_from_proto(in, sp));  // no id
  in.set_id(4);
  in.set_vel_forward(std::nanf(""));
  in.set_vel_left(INFINITY);
  in.set_dribbler(7.0f);
  in.set_kick(sslkit::KICK_FLAT);  // but no speed: no kick
  ASSERT_TRUE(setpoint_from_proto(in, sp));
  EXPECT_EQ(sp.vel_forward, 0.0f);
  EXPECT_EQ(sp.vel_left, 0.0f);
  EXPECT_EQ(sp.dribbler, 1.0f);
  EXPECT_EQ(sp.kick, Kick::None);
  EXPECT_TRUE(sp.kick_on_ball);  // proto defaults
  EXPECT_TRUE(sp.charge);
  in.set_kick_speed(4.0f);
  in.set_kick_on_ball(false);
  ASSERT_TRUE(setpoint_from_proto(in, sp));
  EXPECT_EQ(sp.kick, Kick::Flat);
  EXPECT_EQ(to_air(OutCommand{sp, 0}).trigger, Trigger::Now);
  in.set_id(16);
  EXPECT_FALSE(setpoint_from_proto(in, sp));
}

TEST(RadioSender, ElevenRobotsMakeFourPackets) {
  Sender s({});
  sslkit::RobotCommands m;
  for (unsigned id = 0; id < 11; ++id) {
    auto* c = m.add_commands();
    c->set_id(id);
    c->set_vel_forward(0.1f * static_cast<float>(id));
  }
  s.update(m, 0);
  const Cycle* c = s.poll(0);
  ASSERT_NE(c, nullptr);
  std::uint8_t frames[kMaxPacketsPerCycle][kCommandFrameSize];
  ASSERT_EQ(encode_cycle(*c, frames), 4u);
  std::vector<int> ids;
  for (std::size_t p = 0; p < 4; ++p) {
    CommandFrame f;
    ASSERT_EQ(decode_command(frames[p], kCommandFrameSize, f), Status::Ok);
    EXPECT_EQ(f.index, p);
    EXPECT_EQ(f.last, p == 3);
    EXPECT_EQ(f.count, p == 3 ? 2 : 3);
    for (std::size_t i = 0; i < f.count; ++i) {
      ids.push_back(f.robots[i].id);
      EXPECT_EQ(f.robots[i].vx, velocity_to_air(0.1f * static_cast<float>(f.robots[i].id)));
    }
  }
  EXPECT_EQ(ids, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
}

}  // namespace
}  // namespace sslkit::radio
