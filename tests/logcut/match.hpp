#pragma once
// A synthetic 30 s match: 4 cameras at 50 Hz each, geometry every 3 s, referee
// at 10 Hz with a scripted sequence of commands, a goal and a colour swap.
#include <algorithm>
#include <vector>

#include "records.hpp"

namespace sslkit::logcut::test {

struct ScriptStep {
  double t;  // [s] from the log start
  int command;
  int stage;
};

// t [s] of each command: 0 HALT, 1 STOP, 2 PREPARE_KICKOFF_YELLOW, 3 NORMAL_START,
// 6 STOP, 8 DIRECT_FREE_YELLOW, 10 STOP, 12 DIRECT_FREE_BLUE, 14 STOP (goal for
// yellow at 15), 18 HALT in NORMAL_HALF_TIME, 20 STOP in NORMAL_SECOND_HALF with the
// colours swapped ("Yellows" now plays blue), 22 DIRECT_FREE_BLUE, 24 STOP,
// 26 DIRECT_FREE_YELLOW, 28 STOP.
inline const std::vector<ScriptStep>& script() {
  static const std::vector<ScriptStep> s = {
      {0, Referee::HALT, Referee::NORMAL_FIRST_HALF_PRE},
      {1, Referee::STOP, Referee::NORMAL_FIRST_HALF_PRE},
      {2, Referee::PREPARE_KICKOFF_YELLOW, Referee::NORMAL_FIRST_HALF_PRE},
      {3, Referee::NORMAL_START, Referee::NORMAL_FIRST_HALF},
      {6, Referee::STOP, Referee::NORMAL_FIRST_HALF},
      {8, Referee::DIRECT_FREE_YELLOW, Referee::NORMAL_FIRST_HALF},
      {10, Referee::STOP, Referee::NORMAL_FIRST_HALF},
      {12, Referee::DIRECT_FREE_BLUE, Referee::NORMAL_FIRST_HALF},
      {14, Referee::STOP, Referee::NORMAL_FIRST_HALF},
      {18, Referee::HALT, Referee::NORMAL_HALF_TIME},
      {20, Referee::STOP, Referee::NORMAL_SECOND_HALF},
      {22, Referee::DIRECT_FREE_BLUE, Referee::NORMAL_SECOND_HALF},
      {24, Referee::STOP, Referee::NORMAL_SECOND_HALF},
      {26, Referee::DIRECT_FREE_YELLOW, Referee::NORMAL_SECOND_HALF},
      {28, Referee::STOP, Referee::NORMAL_SECOND_HALF},
  };
  return s;
}

inline std::int64_t at(double s) { return kT0 + static_cast<std::int64_t>(s * 1e9 + 0.5); }

// Ball x [mm] at time t: moves 100 mm per second.
inline double ball_x_mm(std::int64_t t) { return static_cast<double>(t - kT0) * 1e-7; }

inline std::vector<Item> match(double duration_s = 30) {
  std::vector<Item> items;
  const std::int64_t end = at(duration_s);
  // Vision: camera c at 20 ms period, phase 5 ms * c.
  for (std::int64_t t = kT0; t < end; t += 20 * kMs)
    for (unsigned c = 0; c < 4; ++c) {
      std::int64_t tc = t + 5 * kMs * c;
      items.push_back(vision(tc, c, c == 1, ball_x_mm(tc), -500));
    }
  // Geometry every 3 s, 2 ms after the frame.
  for (std::int64_t t = kT0 + 2 * kMs; t < end; t += 3 * kS) items.push_back(geometry(t));
  // Referee at 10 Hz, 1 ms after the frame; a command takes effect at its exact time.
  Ref r;
  std::size_t step = 0;
  for (std::int64_t t = kT0 + kMs; t < end; t += 100 * kMs) {
    while (step < script().size() && at(script()[step].t) <= t) {
      r.command = script()[step].command;
      r.stage = script()[step].stage;
      ++r.counter;
      ++step;
    }
    r.yellow_score = t >= at(15) ? 1 : 0;
    if (t >= at(20)) {
      r.yellow = "Blues";
      r.blue = "Yellows";
    }
    items.push_back(referee(t, r));
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.rec.t_ns < b.rec.t_ns; });
  return items;
}

}  // namespace sslkit::logcut::test
