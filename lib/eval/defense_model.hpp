#pragma once
// Opponent defence models (data/defense-models/*.json): how a team defends OUR
// free kicks. The defence itself is lib/plan's parametric DefenseSetup (the same
// families the planner uses for our own defence: one implementation); this file
// adds what the evaluator needs around it: the name the model is reported
// under, its style, provenance, the rule set it was made for and the per-kick
// position noise of the defenders.
//
//   {
//     "sslkit_defense_model": 1,
//     "name": "wall-heavy",                  // [a-z0-9._-]+, reported in tables
//     "style": "...", "description": "...", "basis": "...",   // free text
//     "rules": "2017",                       // rule set the positions are meant for
//     "position_sigma": 0.05,                // [m] per-kick jitter of every defender
//     "defense": { ... }                     // plan::DefenseSetup JSON (docs/tools/ssl-plan-freekick.md)
//   }
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/runner.hpp"
#include "plan/defense.hpp"

namespace sslkit::eval {

struct DefenseModel {
  static constexpr int kFormatVersion = 1;
  std::string name;
  std::string style, description, basis;
  std::string rules = "2017";
  double position_sigma = 0.05;  // [m]
  plan::DefenseSetup defense;

  // DataError naming `where` and the field.
  static DefenseModel from_json(const nlohmann::json& j, const std::string& where);
  nlohmann::json to_json() const;
};

// The five built-in models (compiled in from data/defense-models/), sorted by name.
const std::vector<std::string>& builtin_model_names();
// Their JSON text; nullptr for an unknown name.
const char* builtin_model_text(const std::string& name);

// Loads opponents from files and directories (every *.json inside, sorted by
// name) or "builtin:NAME" / "builtin" (all five). Empty list: the built-ins.
// Every model is validated; the OpponentModel carries the parsed DefenseModel.
std::vector<OpponentModel> load_opponents(const std::vector<std::string>& specs);
OpponentModel opponent_from_json(const nlohmann::json& j, const std::string& source);

// The parsed model of an opponent loaded by load_opponents().
const DefenseModel& defense_model_of(const OpponentModel& o);

// Writes a model file atomically.
void save_defense_model(const DefenseModel& m, const std::string& path);

}  // namespace sslkit::eval
