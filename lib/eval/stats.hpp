#pragma once
// Statistics of free-kick batches: outcome counting and the Wilson 95 % score
// interval (PLANNING.md §4.1: report Wilson intervals, n >= 1000 for claims).
#include <array>
#include <cstdint>

#include "eval/outcome.hpp"

namespace sslkit::eval {

// z for a two-sided 95 % interval.
constexpr double kZ95 = 1.959963984540054;

struct Interval {
  double lo = 0;  // [1] proportion
  double hi = 0;  // [1]
};

// Wilson score interval for `successes` out of `n` trials; [0, 1] when n == 0.
// Unlike the normal approximation it stays inside [0, 1] and is sensible at
// 0 or n successes (SRC's RoboFEI primitive row: 0/200 -> [0, 1.9 %]).
Interval wilson_interval(std::uint64_t successes, std::uint64_t n, double z = kZ95);

// Two-proportion z statistic (pooled variance) for a1/n1 vs a2/n2; 0 when undefined.
double two_proportion_z(std::uint64_t a1, std::uint64_t n1, std::uint64_t a2, std::uint64_t n2);

// Counts of each outcome over a batch of kicks.
struct OutcomeCounts {
  std::array<std::uint64_t, kOutcomeCount> n{};

  void add(Outcome o, std::uint64_t k = 1) { n[static_cast<int>(o)] += k; }
  std::uint64_t operator[](Outcome o) const { return n[static_cast<int>(o)]; }
  std::uint64_t total() const;
  std::uint64_t goals() const { return (*this)[Outcome::kGoal]; }
  // Goals / kicks; 0 for an empty batch.
  double rate() const;
  Interval goal_interval(double z = kZ95) const { return wilson_interval(goals(), total(), z); }
  OutcomeCounts& operator+=(const OutcomeCounts& o);
  bool operator==(const OutcomeCounts&) const = default;
};

}  // namespace sslkit::eval
