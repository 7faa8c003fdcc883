#include "eval/stats.hpp"

#include <gtest/gtest.h>

namespace sslkit::eval {

// Known values: PLANNING.md §4.1 (SRC Table 1 rows with Wilson intervals, in %).
TEST(EvalStats, WilsonMatchesPublishedIntervals) {
  struct Row { std::uint64_t k, n; double lo, hi; } rows[] = {
      {14, 200, 4.2, 11.4}, {35, 200, 12.9, 23.4}, {0, 200, 0.0, 1.9},  {52, 200, 20.4, 32.5},
      {25, 200, 8.6, 17.8}, {48, 200, 18.6, 30.4}, {7, 200, 1.7, 7.0},  {22, 200, 7.4, 16.1},
      {18, 200, 5.8, 13.8}, {69, 200, 28.3, 41.3}, {61, 200, 24.5, 37.2}, {47, 200, 18.2, 29.8}};
  for (const auto& r : rows) {
    Interval i = wilson_interval(r.k, r.n);
    EXPECT_NEAR(i.lo * 100, r.lo, 0.05) << r.k << "/" << r.n;
    EXPECT_NEAR(i.hi * 100, r.hi, 0.05) << r.k << "/" << r.n;
  }
}

TEST(EvalStats, WilsonEdgeCases) {
  Interval e = wilson_interval(0, 0);
  EXPECT_EQ(e.lo, 0.0);
  EXPECT_EQ(e.hi, 1.0);
  Interval all = wilson_interval(10, 10);
  EXPECT_EQ(all.hi, 1.0);
  EXPECT_NEAR(all.lo, 0.7225, 1e-4);  // 10/10: lower bound n/(n+z^2)
  Interval none = wilson_interval(0, 10);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 1 - 0.7225, 1e-4);
  // Clamped: more successes than trials counts as all.
  EXPECT_EQ(wilson_interval(12, 10).hi, 1.0);
  // The interval shrinks with n and contains the estimate.
  Interval a = wilson_interval(30, 100), b = wilson_interval(300, 1000);
  EXPECT_LT(b.hi - b.lo, a.hi - a.lo);
  EXPECT_LT(a.lo, 0.3);
  EXPECT_GT(a.hi, 0.3);
  // Half-width at 1000 kicks and 20 % is about 2.5 points (PLANNING.md table).
  Interval c = wilson_interval(200, 1000);
  EXPECT_NEAR((c.hi - c.lo) / 2 * 100, 2.5, 0.1);
}

TEST(EvalStats, TwoProportionZMatchesPublished) {
  EXPECT_NEAR(two_proportion_z(14, 200, 35, 200), 3.20, 0.01);
  EXPECT_NEAR(two_proportion_z(0, 200, 52, 200), 7.73, 0.01);
  EXPECT_NEAR(two_proportion_z(18, 200, 69, 200), 6.18, 0.01);
  EXPECT_NEAR(two_proportion_z(22, 200, 61, 200), 4.81, 0.01);
  EXPECT_NEAR(two_proportion_z(69, 200, 47, 200), -2.42, 0.01);
  EXPECT_EQ(two_proportion_z(0, 0, 1, 2), 0.0);
  EXPECT_EQ(two_proportion_z(0, 5, 0, 5), 0.0);
}

TEST(EvalStats, OutcomeCounting) {
  OutcomeCounts c;
  EXPECT_EQ(c.total(), 0u);
  EXPECT_EQ(c.rate(), 0.0);
  c.add(Outcome::kGoal, 3);
  c.add(Outcome::kSaved);
  c.add(Outcome::kIntercepted, 2);
  c.add(Outcome::kOut);
  c.add(Outcome::kTimeout);
  c.add(Outcome::kRuleViolation, 2);
  EXPECT_EQ(c.total(), 10u);
  EXPECT_EQ(c.goals(), 3u);
  EXPECT_DOUBLE_EQ(c.rate(), 0.3);
  OutcomeCounts d = c;
  d += c;
  EXPECT_EQ(d.total(), 20u);
  EXPECT_EQ(d[Outcome::kRuleViolation], 4u);
  EXPECT_FALSE(c == d);
}

TEST(EvalStats, OutcomeNamesRoundTrip) {
  for (Outcome o : kAllOutcomes) EXPECT_EQ(outcome_from_name(outcome_name(o)), o);
  EXPECT_EQ(outcome_name(Outcome::kRuleViolation), "rule_violation");
  EXPECT_FALSE(outcome_from_name("Goal").has_value());
  EXPECT_FALSE(outcome_from_name("").has_value());
}

}  // namespace sslkit::eval
