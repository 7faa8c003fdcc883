// ssl-evaluate run: play N free kicks per opponent defence model and policy, report score rates.
#include <iostream>

#include "commands.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "eval/batch.hpp"
#include "eval/full_chain.hpp"
#include "eval/kick_sim.hpp"
#include "eval/outputs.hpp"

namespace sslkit::evaluate {

Command add_run(CLI::App& parent) {
  struct Options {
    eval::BatchOptions batch;
    eval::ReportOutputs out;
    bool profile = false;
    std::string trace;
  };
  auto opt = std::make_shared<Options>();
  Command c;
  c.app = parent.add_subcommand("run", "play free kicks in batch against opponent defence models");
  auto& b = opt->batch;
  add_batch_options(*c.app, b,
                    "Truth -> policy -> physics (default: the full chain camera model -> fusion -> policy -> "
                    "radio codec -> physics)");
  c.app->add_option("--kicks", b.kicks, "Free kicks per opponent and policy")->check(CLI::Range(1u, 10000000u))
      ->capture_default_str();
  c.app->add_option("--policy", b.policies,
                    "Comma-separated: planner, planner+initial, primitive, random, fixed:ROUTINE (side by side)")
      ->capture_default_str();
  c.app->add_option("--initial-action", b.initial_actions,
                    "Per-opponent initial actions: opponent configurations (data/opponents/*.json); FILE "
                    "applies to the model of the file's name, OPPONENT=FILE to that model, *=FILE to all; "
                    "adds the policy planner+initial")
      ->type_name("[OPPONENT=]FILE...");
  c.app->add_option("--seed", b.seed, "Seed of every random choice")->capture_default_str();
  c.app->add_option("--shard", b.shard, "Play only shard K of N (kick indices i with i % N == K-1); see merge")
      ->type_name("K/N");
  c.app->add_flag("--profile", opt->profile,
                  "Full chain: print the CPU time per kick of each stage (camera model, fusion, policy, radio) "
                  "to stderr");
  c.app->add_option("--trace", opt->trace,
                    "Write a diagnostic trace to FILE: one JSON line per kick (ball events, robot states at "
                    "kicks and captures) and per planner decision")
      ->type_name("FILE");
  opt->out.add_options(*c.app);
  c.app->footer(
      "Examples:\n"
      "  ssl-evaluate run --kicks 200 --policy primitive,planner --json report.json --svg report.svg\n"
      "  ssl-evaluate run --fast --opponents data/defense-models/zonal.json --kicks 1000 --min-rate planner=0.2\n"
      "  ssl-evaluate run --policy planner --initial-action wall-heavy=data/opponents/erforce-like.json\n"
      "  ssl-evaluate run --shard 2/8 --seed 7 --json part2.json -q   # then: ssl-evaluate merge part*.json\n");
  c.run = [opt] {
    opt->out.thresholds();  // usage errors before any work
    eval::ChainProfile prof;
    if (!opt->trace.empty()) eval::kick_trace_open(opt->trace);
    eval::Report r = eval::run_evaluation(opt->batch, opt->profile ? &prof : nullptr);
    eval::kick_trace_commit();
    if (opt->profile) {
      if (opt->batch.fast)
        std::cerr << "ssl-evaluate run: --profile measures the full chain; nothing to report with --fast\n";
      else
        std::cerr << prof.describe() << "\n";
    }
    return opt->out.emit(r, std::cout);
  };
  return c;
}

}  // namespace sslkit::evaluate
