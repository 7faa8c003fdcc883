// ssl-evaluate learn-routines: find per opponent which routine to play from which zone by
// playing every routine of the book on the same kicks (lib/eval/routine_learn.hpp).
#include <iostream>

#include "commands.hpp"
#include "core/cli.hpp"
#include "eval/report.hpp"
#include "eval/routine_learn.hpp"

namespace sslkit::evaluate {

Command add_learn_routines(CLI::App& parent) {
  struct Options {
    eval::RoutineLearnOptions learn;
    std::string candidates;
    std::string json, screen_json;
    std::uint32_t confirm_kicks = 0;
    CLI::Option* confirm = nullptr;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  Command c;
  c.app = parent.add_subcommand("learn-routines",
                                "find per opponent the routine to play from each zone (opponent files)");
  auto& l = opt->learn;
  auto& b = l.batch;
  b.kicks = 200;
  c.app->add_option("-o,--output-dir", l.output_dir,
                    "Directory for OPPONENT.json configurations with zone_routines (the --initial-action format); "
                    "only opponents where the table beats the planner significantly get one")
      ->type_name("DIR")
      ->required();
  add_batch_options(*c.app, b, "Truth -> policy -> physics (default: the full chain, as run)");
  c.app->add_option("--kicks", b.kicks, "Screen kicks per opponent and routine")
      ->check(CLI::Range(1u, 10000000u))
      ->capture_default_str();
  c.app->add_option("--candidates", opt->candidates, "Comma-separated routine names to screen (default: the whole book)")
      ->type_name("LIST");
  c.app->add_option("--prior-kicks", l.prior_kicks,
                    "Shrinkage: an opponent's rate from a zone counts as this many kicks at the routine's rate from "
                    "that zone over all opponents (0: none)")
      ->capture_default_str();
  c.app->add_flag("--generic", l.generic,
                  "One table for every opponent (rates pooled over them), written as default.json: for opponents "
                  "without a file of their own (run --initial-action '*=FILE', ssl-plan-freekick's default)");
  c.app->add_flag("--formations", l.formations,
                  "With --generic: also per defence set-up seen at the command (blockers at the ball, markers, "
                  "robots at the defence area, a deep goalie) within each zone, shrunk toward the zone by "
                  "--prior-kicks (formation_routines)");
  c.app->add_option("--top", l.top, "Routines kept per zone (more than 1: the planner chooses among them)")
      ->check(CLI::Range(1u, 60u))
      ->capture_default_str();
  c.app->add_option("--alpha", l.alpha,
                    "Significance level: exact one-sided McNemar of the table against the planner on the paired "
                    "confirmation kicks")
      ->capture_default_str();
  c.app->add_option("--min-gain", l.min_gain, "Minimum goal-rate gain over the planner (0.02 = 2 points)")
      ->capture_default_str();
  opt->confirm = c.app->add_option("--confirm-kicks", opt->confirm_kicks,
                                   "Fresh kicks per opponent that confirm the table (default: --kicks; 0: no "
                                   "confirmation and nothing written)")
                      ->check(CLI::Range(0u, 10000000u));
  c.app->add_option("--seed", b.seed, "Training seed (evaluate on another one)")->capture_default_str();
  c.app->add_option("--json", opt->json, "Every routine's counts per zone and the decisions (written atomically)")
      ->type_name("FILE");
  c.app->add_option("--screen-json", opt->screen_json,
                    "The screen's report (every kick, the format of run --json; merge, --md, --svg read it)")
      ->type_name("FILE");
  c.app->add_option("--screen", l.screen_report,
                    "Decide on a screen saved by --screen-json instead of playing it again (same seed, kicks, "
                    "opponents, candidates; e.g. another --prior-kicks)")
      ->type_name("FILE")
      ->check(CLI::ExistingFile);
  c.app->add_flag("-q,--quiet", opt->quiet, "No table on stdout");
  c.app->footer(
      "Examples:\n"
      "  ssl-evaluate learn-routines --fast --kicks 200 --confirm-kicks 400 --seed 4 -o learned/\n"
      "  ssl-evaluate run --fast --kicks 1000 --seed 2017 --policy planner,planner+initial --initial-action learned/*.json\n"
      "  ssl-evaluate learn-routines --fast --opponents builtin:zonal --candidates side-direct-shot,corner-short -o learned/\n");
  c.run = [opt] {
    auto& lo = opt->learn;
    lo.candidates = split_list(opt->candidates);
    if (opt->confirm->count()) lo.confirm_kicks = opt->confirm_kicks;
    eval::RoutineLearnResult r = eval::learn_zone_routines(lo);
    eval::write_routine_files(r, lo.output_dir);
    if (!opt->json.empty()) eval::write_text_atomic(opt->json, eval::routine_result_json(r).dump(1) + "\n");
    if (!opt->screen_json.empty()) eval::write_text_atomic(opt->screen_json, eval::report_json_text(r.screen));
    if (!opt->quiet) std::cout << eval::format_routine_table(r);
    return 0;
  };
  return c;
}

}  // namespace sslkit::evaluate
