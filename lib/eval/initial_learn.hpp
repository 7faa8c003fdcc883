#pragma once
// `ssl-evaluate learn-initial`: how a team FINDS the per-opponent initial action of SRC's
// Table 4 change. For every opponent defence model it plays the same N free kicks with the
// plain planner and with the planner forced to each candidate initial action (lib/plan's
// InitialAction: pass / lob / shoot / dribble / wait, pass and lob optionally to one receiving
// role), all through lib/eval's batch runner, and keeps the best candidate only where it
// beats the plain planner significantly.
//
// Statistics: the planner and planner+initial share each kick's restart, scene and kick seed
// (Policy::seed_name), so the comparison is PAIRED. The test is the exact one-sided McNemar
// (sign) test on the discordant kicks (candidate scores and the planner does not: b; the
// reverse: c; under "no gain" b ~ Bin(b + c, 1/2)).
// Two stages (default): the screen (all candidates, `kicks` each) only SELECTS the candidate
// with the most goals; a confirmation batch of `confirm_kicks` fresh kicks (a seed derived from
// the training seed: other restarts, other kick seeds) plays the planner and that candidate
// again, and the candidate is written only if it gains >= min_gain there with p < alpha. The
// selection never sees the confirmation kicks, so no multiplicity correction is needed and the
// confirmation's gain is an unbiased estimate (the best of K screened is optimistic).
// With confirm_kicks == 0 the screen decides alone, its p Bonferroni-corrected (x K candidates).
// Wilson 95 % intervals are shown for every rate.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/batch.hpp"
#include "eval/runner.hpp"
#include "plan/opponent.hpp"
#include "plan/routines.hpp"

namespace sslkit::eval {

struct LearnOptions {
  // Opponents, kicks, seed, rules, restarts, routines, fast, threads, progress as for `run`;
  // policies, initial_actions and shard are ignored (the learner sets them).
  BatchOptions batch;
  // Candidate initial actions: "pass", "lob", "shoot", "dribble", "wait", "pass(ROLE)" /
  // "pass:ROLE", "lob(ROLE)" / "lob:ROLE". Empty: default_candidates(book, roles).
  std::vector<std::string> candidates;
  unsigned roles = 4;      // default set: pass and lob to the `roles` most common receiving roles
  double alpha = 0.05;     // family-wise significance level per opponent (Bonferroni over candidates)
  double min_gain = 0.0;   // [1] minimum goal-rate gain over the plain planner (0.02 = 2 points)
  // Kicks per opponent of the confirmation stage (planner and the screen's best candidate);
  // unset: the same as batch.kicks; 0: no confirmation (Bonferroni on the screen).
  std::optional<std::uint32_t> confirm_kicks;
  std::string output_dir;  // where OPPONENT.json files go (empty: nothing written)
};

// The default candidate set of a routine book: the five action types with any receiver, then
// pass and lob to each of the `roles` receiving roles (receive/run behaviour) that occur in
// the most routines (ties by name); a role restricts the kicker's first pass to that role.
std::vector<plan::InitialAction> default_candidates(const plan::RoutineBook& book, unsigned roles);
// "lob", "pass(far-post)", "pass:far-post"; UsageError naming `where` on an unknown type,
// a role on shoot/dribble/wait, or a role no receiving role of `book` has.
plan::InitialAction parse_candidate(const std::string& text, const plan::RoutineBook& book,
                                    const std::string& where);

// Exact one-sided McNemar p-value: P(X >= b) for X ~ Bin(b + c, 1/2); 1 when b + c == 0.
double mcnemar_one_sided(std::uint64_t b, std::uint64_t c);

struct CandidateResult {
  plan::InitialAction action;
  OutcomeCounts counts;
  std::uint64_t wins = 0;    // kicks this candidate scored and the planner did not (b)
  std::uint64_t losses = 0;  // kicks the planner scored and this candidate did not (c)
  double p = 1;              // mcnemar_one_sided(wins, losses)
  double p_adjusted = 1;     // min(1, p * number of candidates)
};

struct OpponentLearnResult {
  std::string opponent;
  OutcomeCounts planner;
  std::vector<CandidateResult> candidates;  // in candidate order
  int best = -1;                            // most goals (ties: lower p, then order); -1 if none
  // The confirmation of `best` on fresh kicks (confirmed == false: not run, because there was
  // no screen gain or confirm_kicks == 0).
  bool confirmed = false;
  OutcomeCounts confirm_planner;
  CandidateResult confirm;                  // p_adjusted == p (one pre-selected candidate)
  bool chosen = false;                      // best passes the gain and significance test
  std::string reason;                       // why (not) chosen, one line
  std::string file;                         // written file, if any
};

struct LearnResult {
  nlohmann::json config;  // the baseline batch's configuration + learner settings
  std::vector<OpponentLearnResult> opponents;
};

// Makes the kick simulator for one batch configuration. Default (empty): the one `run` uses
// (make_kick_simulator with make_kick_settings: --fast or the full chain). Tests inject fakes.
using SimulatorMaker = std::function<SimulatorFactory(const BatchConfig&)>;

// The seed of the confirmation batch for a training seed (differs from it).
std::uint64_t confirm_seed(std::uint64_t training_seed);

// Plays the batches (1 + candidates, each over every opponent, through run_batch; then one
// confirmation batch over the opponents with a screen gain) and decides.
// Deterministic for a seed: the result does not depend on threads or scheduling.
// Writes nothing; see write_learned.
LearnResult learn_initial_actions(const LearnOptions& o, const SimulatorMaker& make = {});

// The opponent configuration file of a chosen candidate (the format --initial-action and
// ssl-plan-freekick --opponent read: name, description with the evidence, initial_action).
std::string learned_file_text(const LearnResult& r, const OpponentLearnResult& o);
// File name of an opponent's configuration in the output directory (name made file-safe).
std::string learned_file_name(const std::string& opponent);

// Writes DIR/OPPONENT.json (atomically) for every chosen opponent and sets `file`. For an
// opponent without a gap nothing is written; an older file there that this learner wrote (its
// description says so) is removed so the directory never holds a stale action; any other file
// is left and warned about. Creates the directory if needed.
void write_learned(LearnResult& r, const std::string& output_dir);

// The stdout table: one row per opponent and action (planner first), then the decisions.
std::string format_learn_table(const LearnResult& r);
// Everything as JSON (deterministic; for --json).
nlohmann::json learn_result_json(const LearnResult& r);

}  // namespace sslkit::eval
