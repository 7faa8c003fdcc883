#include <gtest/gtest.h>

#include "core/motor_model.hpp"
#include "core/pid.hpp"
#include "core/scheduler.hpp"
#include "core/watchdog.hpp"

namespace {

// First-order plant: speed follows duty * 100 rad/s with tau 20 ms.
struct Plant {
  float speed = 0, gain = 100, tau = 0.02f;
  void step(float duty, float dt) { speed += (duty * gain - speed) * dt / (tau + dt); }
};

TEST(FirmwarePid, TracksSetpointAt1kHz) {
  fw::Pid pid;
  Plant plant;
  for (int i = 0; i < 500; ++i) plant.step(pid.step(40.0f, plant.speed, 0.001f), 0.001f);
  EXPECT_NEAR(plant.speed, 40.0f, 0.2f);
  EXPECT_FALSE(pid.saturated());
}

TEST(FirmwarePid, OutputSaturates) {
  fw::Pid pid({1.0f, 10.0f, 0.0f, -0.5f, 0.8f});
  EXPECT_FLOAT_EQ(pid.step(1000.0f, 0.0f, 0.001f), 0.8f);
  EXPECT_TRUE(pid.saturated());
  EXPECT_FLOAT_EQ(pid.step(-1000.0f, 0.0f, 0.001f), -0.5f);
}

TEST(FirmwarePid, AntiWindupRecoversQuickly) {
  // A blocked wheel for 2 s at an unreachable set-point: without anti-windup
  // the integrator would hold ki * err * 2 s = 0.4 * 50 * 2 = 40 (duty units).
  fw::Pid pid;
  for (int i = 0; i < 2000; ++i) pid.step(50.0f, 0.0f, 0.001f);
  EXPECT_LE(pid.integral(), 1.0f);
  // Released to a reachable set-point: settles without a long overshoot.
  Plant plant;
  float peak = 0;
  for (int i = 0; i < 300; ++i) {
    plant.step(pid.step(20.0f, plant.speed, 0.001f), 0.001f);
    peak = std::max(peak, plant.speed);
  }
  EXPECT_LT(peak, 20.0f * 1.5f);
  EXPECT_NEAR(plant.speed, 20.0f, 0.5f);
}

TEST(FirmwarePid, DerivativeOnMeasurementIgnoresSetpointSteps) {
  fw::Pid pid({0.0f, 0.0f, 1.0f, -100.0f, 100.0f});
  pid.step(0.0f, 0.0f, 0.001f);
  EXPECT_FLOAT_EQ(pid.step(50.0f, 0.0f, 0.001f), 0.0f);    // set-point jump: no kick
  EXPECT_NEAR(pid.step(50.0f, 0.01f, 0.001f), -10.0f, 1e-3);  // measurement moves: damping
}

TEST(FirmwareWatchdog, FreshForExactlyTimeout) {
  fw::CommandWatchdog wd(100);
  EXPECT_FALSE(wd.fresh(0));  // never fed
  wd.feed(1000);
  EXPECT_TRUE(wd.fresh(1000));
  EXPECT_TRUE(wd.fresh(1099));
  EXPECT_FALSE(wd.fresh(1100));
  wd.feed(0xFFFFFFF0u);  // across the 32-bit tick wrap
  EXPECT_TRUE(wd.fresh(0x00000050u));
  EXPECT_FALSE(wd.fresh(0x00000054u));
}

TEST(FirmwareScheduler, RunsAtRatesAndCountsOverruns) {
  fw::Scheduler<3> s;
  int a = 0, b = 0;
  s.add([](void* c, std::uint32_t) { ++*static_cast<int*>(c); }, &a, 1, 0);
  s.add([](void* c, std::uint32_t) { ++*static_cast<int*>(c); }, &b, 10, 3);
  for (std::uint32_t t = 0; t < 100; ++t) s.run(t);
  EXPECT_EQ(a, 100);
  EXPECT_EQ(b, 10);
  EXPECT_EQ(s.overruns(0), 0u);
  s.run(150);  // the loop stalled 50 ms: run once, re-base, count it
  EXPECT_EQ(a, 101);
  EXPECT_EQ(s.overruns(0), 1u);
  s.run(150);
  EXPECT_EQ(a, 101);
  s.run(151);
  EXPECT_EQ(a, 102);
  EXPECT_FALSE(s.add([](void*, std::uint32_t) {}, nullptr, 0));
}

}  // namespace
