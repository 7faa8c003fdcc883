#include "eval/stats.hpp"

#include <algorithm>
#include <cmath>

namespace sslkit::eval {

std::string_view outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kGoal: return "goal";
    case Outcome::kSaved: return "saved";
    case Outcome::kIntercepted: return "intercepted";
    case Outcome::kOut: return "out";
    case Outcome::kTimeout: return "timeout";
    case Outcome::kRuleViolation: return "rule_violation";
  }
  return "unknown";
}

std::optional<Outcome> outcome_from_name(std::string_view name) {
  for (Outcome o : kAllOutcomes)
    if (outcome_name(o) == name) return o;
  return std::nullopt;
}

Interval wilson_interval(std::uint64_t successes, std::uint64_t n, double z) {
  if (n == 0) return {0.0, 1.0};
  successes = std::min(successes, n);
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = z * z;
  const double denom = 1 + z2 / nn;
  const double centre = (p + z2 / (2 * nn)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / denom;
  // At 0 or n successes the bound is exactly 0 or 1; avoid a rounding residue.
  double lo = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  double hi = successes == n ? 1.0 : std::min(1.0, centre + half);
  return {lo, hi};
}

double two_proportion_z(std::uint64_t a1, std::uint64_t n1, std::uint64_t a2, std::uint64_t n2) {
  if (n1 == 0 || n2 == 0) return 0;
  const double p1 = static_cast<double>(a1) / static_cast<double>(n1);
  const double p2 = static_cast<double>(a2) / static_cast<double>(n2);
  const double p = static_cast<double>(a1 + a2) / static_cast<double>(n1 + n2);
  const double se = std::sqrt(p * (1 - p) * (1.0 / static_cast<double>(n1) + 1.0 / static_cast<double>(n2)));
  return se > 0 ? (p2 - p1) / se : 0.0;
}

std::uint64_t OutcomeCounts::total() const {
  std::uint64_t t = 0;
  for (auto k : n) t += k;
  return t;
}

double OutcomeCounts::rate() const {
  const auto t = total();
  return t == 0 ? 0.0 : static_cast<double>(goals()) / static_cast<double>(t);
}

OutcomeCounts& OutcomeCounts::operator+=(const OutcomeCounts& o) {
  for (int i = 0; i < kOutcomeCount; ++i) n[i] += o.n[i];
  return *this;
}

}  // namespace sslkit::eval
