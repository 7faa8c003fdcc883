// ssl-evaluate merge: merge the reports of a --shard split into the report of the whole batch.
#include <iostream>

#include "commands.hpp"
#include "core/cli.hpp"
#include "eval/outputs.hpp"
#include "eval/report.hpp"

namespace sslkit::evaluate {

Command add_merge(CLI::App& parent) {
  struct Options {
    std::vector<std::string> inputs;
    eval::ReportOutputs out;
  };
  auto opt = std::make_shared<Options>();
  Command c;
  c.app = parent.add_subcommand("merge", "merge the JSON reports of --shard runs (same seed and configuration)");
  c.app->add_option("reports", opt->inputs, "Shard reports written by `run --shard K/N --json FILE`")
      ->required()
      ->check(CLI::ExistingFile);
  opt->out.add_options(*c.app);
  c.app->footer(
      "Example:\n  for k in 1 2 3 4; do ssl-evaluate run --shard $k/4 --seed 7 --json part$k.json -q & done; wait\n"
      "  ssl-evaluate merge part*.json --json report.json --min-rate planner=0.2\n");
  c.run = [opt] {
    opt->out.thresholds();  // usage errors before any reading
    std::vector<eval::Report> parts;
    for (const auto& f : opt->inputs) parts.push_back(eval::read_report_file(f));
    eval::Report merged = eval::merge_reports(parts, opt->inputs);
    return opt->out.emit(merged, std::cout);
  };
  return c;
}

}  // namespace sslkit::evaluate
