// Cooperative scheduler: modules run from the main loop at their own period.
// A late task is run once and re-based instead of being run repeatedly to
// catch up; falling more than one period behind counts as an overrun.
#pragma once

#include <cstdint>

namespace fw {

template <int N>
class Scheduler {
 public:
  using Fn = void (*)(void* ctx, std::uint32_t now_ms);
  bool add(Fn fn, void* ctx, std::uint32_t period_ms, std::uint32_t first_ms = 0) {
    if (count_ >= N || period_ms == 0) return false;
    tasks_[count_++] = Task{fn, ctx, period_ms, first_ms, 0, 0};
    return true;
  }
  // Runs every due task once; returns how many ran.
  int run(std::uint32_t now_ms) {
    int ran = 0;
    for (int i = 0; i < count_; ++i) {
      Task& t = tasks_[i];
      // Signed difference: "due" across the tick wrap too.
      if (static_cast<std::int32_t>(now_ms - t.next) < 0) continue;
      t.fn(t.ctx, now_ms);
      ++t.runs;
      t.next += t.period;
      if (static_cast<std::int32_t>(now_ms - t.next) >= 0) {
        // Never run twice in one tick; count it when whole slots were lost.
        if (now_ms != t.next) ++t.overruns;
        t.next = now_ms + t.period;
      }
      ++ran;
    }
    return ran;
  }
  std::uint32_t runs(int i) const { return tasks_[i].runs; }
  std::uint32_t overruns(int i) const { return tasks_[i].overruns; }
  int size() const { return count_; }

 private:
  struct Task {
    Fn fn;
    void* ctx;
    std::uint32_t period;
    std::uint32_t next;
    std::uint32_t runs;
    std::uint32_t overruns;
  };
  Task tasks_[N] = {};
  int count_ = 0;
};

}  // namespace fw
