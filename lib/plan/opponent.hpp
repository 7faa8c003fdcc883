#pragma once
// Per-opponent configuration (data/opponents/*.json; schema in docs/tools/ssl-plan-freekick.md):
// the SRC "initial action" that forces the place kicker's first action (the paper's Table 4
// change), allow/deny lists of routines, our defence set-up at THEIR free kicks, the model of
// how THEY react at ours, and the planner's reward weights.
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "plan/defense.hpp"
#include "plan/race.hpp"
#include "plan/routines.hpp"

namespace sslkit::plan {

enum class ActionType { kAny, kPass, kLob, kShoot, kDribble, kWait };
const char* action_type_name(ActionType t);

struct InitialAction {
  ActionType type = ActionType::kAny;  // kAny: the planner decides
  std::string role;                    // receiver role for pass/lob ("" = any receiver)
  bool forced() const { return type != ActionType::kAny; }
  std::string describe() const;        // e.g. "pass(far-post)", "" when not forced
};

// Reward weights (PLANNING.md: -1 per primitive; the goal must dominate).
struct Rewards {
  double step = -1;           // per primitive
  double goal = 1000;
  double pass = 30;           // a pass that gets through the opponents
  double intercepted = -100;
  double out = -50;
  double loose = -20;
  double saved = -10;         // shot saved or blocked
  double timeout = -200;      // the restart deadline passed
  // Per second spent waiting for the formation: the defence sets up too, which the planning
  // model does not play (its opponents move at random). Fitted on seed 1 (s4-value): a routine
  // that waited was valued ~550 at the command and ~150 at its kick ~2.5 s later (-160 per s).
  double wait = -150;
};

struct OpponentConfig {
  std::string name = "default";
  InitialAction initial;
  std::vector<std::string> allow;  // patterns: routine name with '*' wildcards or "zone:ZONE"; empty = all
  std::vector<std::string> deny;
  // Per free-kick zone (classify_zone of the ball at the command), the routines this opponent
  // is played with there (JSON "zone_routines": {"corner": [patterns], ...}; same patterns as
  // allow). A zone without an entry keeps allow/deny alone. Written by `ssl-evaluate
  // learn-routines`: which routine works from where is an offline finding per opponent, like
  // the initial action; the search still plays the chosen routine's actions.
  std::map<Zone, std::vector<std::string>> zone_routines;
  // Per zone and observed defence set-up (Formation::key(), e.g. "b3-m0-w2"), the routines to
  // play there (JSON "formation_routines": {"corner": {"b3-m0-w2": [patterns]}}); it takes
  // precedence over the zone's zone_routines entry, a set-up without an entry falls back to it.
  // Written by `ssl-evaluate learn-routines --formations`.
  std::map<Zone, std::map<std::string, std::vector<std::string>>> formation_routines;
  DefenseSetup defense;            // OUR set-up when THEY take a free kick
  MotionLimits model = MotionLimits::opponent();  // how THEIR robots move after our kick (races)
  // Who of THEM runs for the ball after our kick (JSON "race": {"chase": "ball|receiver|hold"
  // or "chasers": N, "hold_radius": m}); unset: the planner's RaceParams::chase.
  std::optional<ChaseRule> race;
  Rewards rewards;

  bool allowed(const Routine& r) const;
  // allowed(r) and, when routines_for(zone, formation) has a list, one of its patterns matches.
  bool allowed(const Routine& r, Zone zone, const std::string& formation = "") const;
  // The routine patterns for a kick from `zone` against the set-up `formation`: the
  // formation_routines entry, else the zone_routines entry, else nullptr (no restriction).
  const std::vector<std::string>* routines_for(Zone zone, const std::string& formation = "") const;
  static OpponentConfig from_json(const nlohmann::json& j, const std::string& where);
  static OpponentConfig load(const std::string& path);
};

// '*' matches any run of characters.
bool glob_match(const std::string& pattern, const std::string& s);

}  // namespace sslkit::plan
