#pragma once
// How one free kick ended. The split every evaluation reports (issue 9):
// goal, saved (keeper or a defender blocked the shot), intercepted (the
// defence won the ball before a shot), out (ball left the field without a
// goal), timeout (no shot before the deadline / the episode limit), rule
// violation (the attack broke a rule: speed cap, double touch, ...).
#include <array>
#include <optional>
#include <string_view>

namespace sslkit::eval {

enum class Outcome : int {
  kGoal = 0,
  kSaved = 1,
  kIntercepted = 2,
  kOut = 3,
  kTimeout = 4,
  kRuleViolation = 5,
};
constexpr int kOutcomeCount = 6;

constexpr std::array<Outcome, kOutcomeCount> kAllOutcomes = {
    Outcome::kGoal, Outcome::kSaved,   Outcome::kIntercepted,
    Outcome::kOut,  Outcome::kTimeout, Outcome::kRuleViolation};

// Stable lower-case names used in JSON, tables and tests ("goal", "saved",
// "intercepted", "out", "timeout", "rule_violation").
std::string_view outcome_name(Outcome o);
std::optional<Outcome> outcome_from_name(std::string_view name);

}  // namespace sslkit::eval
