// ssl-evaluate learn-initial: find each opponent's initial action (SRC's Table 4 change) by
// playing the same kicks with the plain planner and with every candidate initial action.
#include <iostream>

#include "commands.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "eval/initial_learn.hpp"
#include "eval/report.hpp"

namespace sslkit::evaluate {

Command add_learn_initial(CLI::App& parent) {
  struct Options {
    eval::LearnOptions learn;
    std::string candidates;
    std::string json;
    std::uint32_t confirm_kicks = 0;
    CLI::Option* confirm = nullptr;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  Command c;
  c.app = parent.add_subcommand("learn-initial",
                                "find per-opponent initial actions that beat the plain planner (opponent files)");
  auto& l = opt->learn;
  auto& b = l.batch;
  b.kicks = 200;
  c.app->add_option("-o,--output-dir", l.output_dir,
                    "Directory for OPPONENT.json configurations (the --initial-action format); only opponents "
                    "with a significant gain get one")
      ->type_name("DIR")
      ->required();
  add_batch_options(*c.app, b, "Truth -> policy -> physics (default: the full chain, as run)");
  c.app->add_option("--kicks", b.kicks, "Training kicks per opponent and action")
      ->check(CLI::Range(1u, 10000000u))
      ->capture_default_str();
  c.app->add_option("--candidates", opt->candidates,
                    "Comma-separated initial actions to try: pass, lob, shoot, dribble, wait, pass:ROLE, lob:ROLE "
                    "(default: the five types + pass/lob to the --roles most common receiving roles)")
      ->type_name("LIST");
  c.app->add_option("--roles", l.roles, "Default candidates: pass/lob to this many receiving roles")
      ->capture_default_str();
  c.app->add_option("--alpha", l.alpha,
                    "Significance level per opponent (exact one-sided McNemar on the paired confirmation kicks; "
                    "with --confirm-kicks 0 on the screen, Bonferroni over the candidates)")
      ->capture_default_str();
  c.app->add_option("--min-gain", l.min_gain, "Minimum goal-rate gain over the planner (0.02 = 2 points)")
      ->capture_default_str();
  opt->confirm = c.app->add_option("--confirm-kicks", opt->confirm_kicks,
                                   "Fresh kicks per opponent that confirm the screen's best candidate against the "
                                   "planner (default: --kicks; 0: decide on the screen, Bonferroni over the candidates)")
                      ->check(CLI::Range(0u, 10000000u));
  c.app->add_option("--seed", b.seed, "Training seed (evaluate on another one)")->capture_default_str();
  c.app->add_option("--json", opt->json, "Every candidate's counts, p-values and the decisions (written atomically)")
      ->type_name("FILE");
  c.app->add_flag("-q,--quiet", opt->quiet, "No table on stdout");
  c.app->footer(
      "Examples:\n"
      "  ssl-evaluate learn-initial --fast --kicks 200 --seed 1 -o learned/\n"
      "  ssl-evaluate run --fast --kicks 1000 --seed 2017 --policy planner --initial-action learned/*.json\n"
      "  ssl-evaluate learn-initial --opponents builtin:zonal --candidates lob,pass:far-post,shoot -o learned/\n"
      "  ssl-evaluate learn-initial --fast --kicks 400 --confirm-kicks 1000 --alpha 0.01 -o learned/\n");
  c.run = [opt] {
    auto& lo = opt->learn;
    lo.candidates = split_list(opt->candidates);
    if (opt->confirm->count()) lo.confirm_kicks = opt->confirm_kicks;
    eval::LearnResult r = eval::learn_initial_actions(lo);
    eval::write_learned(r, lo.output_dir);
    if (!opt->json.empty()) eval::write_text_atomic(opt->json, eval::learn_result_json(r).dump(1) + "\n");
    if (!opt->quiet) std::cout << eval::format_learn_table(r);
    return 0;
  };
  return c;
}

}  // namespace sslkit::evaluate
