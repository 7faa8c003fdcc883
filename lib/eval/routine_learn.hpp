#pragma once
// `ssl-evaluate learn-routines`: which routine of the book to play from which zone against one
// opponent, found offline in the simulator (the same kind of per-opponent finding as SRC's
// initial action, one level up: the routine instead of its first action).
//
// Why: the planner's model values routines from a hand-made race and shot model; against a
// given defence it ranks them poorly (session 7: rank correlation -0.93 over the top routines),
// so its root choice scores below several of its own routines played alone. Playing every
// routine on the same kicks measures what the model only guesses.
//
// Method. Screen: one batch with the planner and fixed:R for every candidate routine R on the
// same N kicks per opponent (same restarts and scenes). A kick's zone is lib/plan's
// classify_zone of its restart (what the planner sees at the command). Per opponent and zone the
// routine with the highest shrunken rate is kept:
//     score(R, opp, zone) = (goals(R, opp, zone) + m * pooled(R, zone)) / (kicks(opp, zone) + m)
// pooled(R, zone) the routine's rate from that zone over every opponent of the screen, m =
// prior_kicks. Why this prior: much of a routine's worth from a zone holds against every
// defence, and where a defence differs its own kicks outweigh the prior as they accumulate.
// Session 8: 5-fold cross-validation on training seed 4 (200 kicks per opponent): m = 40
// 38.8 %, one table for all opponents 39.6 %, no prior 37.5 %, a prior toward the routine's
// rate over all zones 36.4-38.1 % (m = 20-80), side-direct-shot alone 34.6 %; with 400 kicks per
// opponent (seed 5) the per-opponent tables beat one table for all by 4.6 points on the
// confirmation kicks (39.9 vs 35.3 %).
// generic: one table from the rates pooled over the opponents (prior_kicks is not used), checked
// the same way with every opponent's confirmation kicks pooled. Session 9, leave-one-opponent-out
// on training seed 4: such a table learned on four styles scores on the fifth what the best
// single routine does (34.6 %), well above the planner's own root choice (20.6 %).
// Confirmation: fresh kicks (a seed derived from the training seed) play the planner, the
// planner restricted to the learned table (policy planner+initial with the file), and the
// screen's best single routine of each opponent (fixed:R, all zones). The table is written only
// if it beats the planner there by >= min_gain with exact one-sided McNemar p < alpha; its gain
// over the best single routine is reported alongside (the bar).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/batch.hpp"
#include "eval/initial_learn.hpp"
#include "eval/runner.hpp"
#include "plan/routines.hpp"

namespace sslkit::eval {

struct RoutineLearnOptions {
  // Opponents, kicks, seed, rules, restarts, routines, fast, threads, progress as for `run`;
  // policies, initial_actions and shard are ignored (the learner sets them).
  BatchOptions batch;
  std::vector<std::string> candidates;  // routine names; empty: every routine of the book
  double prior_kicks = 40;              // m above [kicks]; 0: each opponent's own rate
  unsigned top = 1;                     // routines kept per zone (> 1: the planner chooses among them)
  // One table for every opponent (the name "default"): per zone the routines with the best rate
  // pooled over all the screen's opponents, confirmed on all their fresh kicks together. For
  // opponents nobody has a file for: run --initial-action '*=default.json', ssl-plan-freekick's
  // default configuration.
  bool generic = false;
  // With generic: also per observed defence set-up (plan::observe_formation of each kick's scene
  // at the command) within each zone, shrunk toward the zone's pooled rate by prior_kicks; entries
  // whose routine differs from the zone's are written as formation_routines.
  bool formations = false;
  double alpha = 0.05;
  double min_gain = 0.0;                // [1] over the planner in the confirmation
  // Kicks per opponent of the confirmation; unset: the same as batch.kicks; 0: none (then
  // nothing is written: the screen's own estimate of its winners is optimistic).
  std::optional<std::uint32_t> confirm_kicks;
  std::string output_dir;               // where OPPONENT.json files go (empty: nothing written)
  // A screen played before (its --screen-json): used instead of playing it again, so another
  // prior or --top decides on the same kicks. Its configuration must be the one this run would
  // play (seed, kicks, opponents and their hashes, candidates, rules, restarts, mode); DataError
  // naming the file otherwise.
  std::string screen_report;
};

struct ZoneRoutines {
  plan::Zone zone = plan::Zone::kCentral;
  std::uint64_t kicks = 0;              // screen kicks of this opponent from the zone
  std::vector<std::string> routines;    // best first, `top` of them
  std::vector<OutcomeCounts> counts;    // their screen counts in the zone
  std::vector<double> scores;           // their shrunken rates
  OutcomeCounts planner;                // the planner's screen counts in the zone
};

// One (zone, defence set-up) cell of a formation table.
struct FormationRoutine {
  plan::Zone zone = plan::Zone::kCentral;
  std::string formation;               // plan::Formation::key()
  std::uint64_t kicks = 0;             // screen kicks (all opponents) from the zone against it
  std::string routine;                 // the best by score
  OutcomeCounts counts;                // its screen counts there
  double score = 0;                    // (goals + m * zone rate) / (kicks + m)
};

struct RoutineLearnOpponent {
  std::string opponent;
  OutcomeCounts planner;                          // screen, all zones
  std::vector<OutcomeCounts> routines;            // screen, per candidate, all zones
  std::string best_fixed;                         // the screen's best single routine
  std::vector<ZoneRoutines> zones;                // zones with screen kicks, in Zone order
  std::vector<FormationRoutine> formations;       // --formations: where the set-up changes the choice
  OutcomeCounts table_screen;                     // the table's in-sample screen counts (optimistic)
  bool confirmed = false;
  OutcomeCounts confirm_planner, confirm_table, confirm_fixed;
  std::uint64_t wins = 0, losses = 0;             // table vs planner, confirmation kicks
  double p = 1;                                   // mcnemar_one_sided(wins, losses)
  std::uint64_t wins_fixed = 0, losses_fixed = 0; // table vs best_fixed, confirmation kicks
  bool chosen = false;
  std::string reason;
  std::string file;
};

struct RoutineLearnResult {
  nlohmann::json config;
  Report screen;  // every kick of the screen (for --screen-json and later analyses)
  std::vector<std::string> candidates;
  std::vector<RoutineLearnOpponent> opponents;
};

// The confirmation seed of learn-routines for a training seed (differs from it and from
// learn-initial's).
std::uint64_t routine_confirm_seed(std::uint64_t training_seed);

// Plays the screen and the confirmation and decides. Deterministic for a seed (any threads).
RoutineLearnResult learn_zone_routines(const RoutineLearnOptions& o, const SimulatorMaker& make = {});

// The per-zone choice from screen cells (exposed for tests): per zone, the `top` candidates by
// score, ties by the prior then candidate order. `zone_of[i]` is kick i's zone; `pooled[k]` maps
// each zone to candidate k's rate from it over all opponents (a zone missing: 0).
std::vector<ZoneRoutines> choose_zone_routines(const std::vector<std::string>& candidates,
                                               const std::vector<const Cell*>& cells, const Cell& planner,
                                               const std::vector<plan::Zone>& zone_of,
                                               const std::vector<std::map<plan::Zone, double>>& pooled,
                                               double prior_kicks, unsigned top);

// The opponent file of a chosen table (name, description with the evidence, zone_routines):
// the format --initial-action and ssl-plan-freekick --opponent read.
std::string routine_file_text(const RoutineLearnResult& r, const RoutineLearnOpponent& o);
// Writes DIR/OPPONENT.json for every chosen opponent; removes an older file of this learner
// for the others (learn::write_or_remove).
void write_routine_files(RoutineLearnResult& r, const std::string& output_dir);
std::string format_routine_table(const RoutineLearnResult& r);
nlohmann::json routine_result_json(const RoutineLearnResult& r);

}  // namespace sslkit::eval
