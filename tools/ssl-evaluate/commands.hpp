#pragma once
// ssl-evaluate's subcommands, one file each (cmd_*.cpp), so each capability
// stays separate. Every add_* registers its options on `parent` and returns the
// subcommand and the function that runs it once parsing succeeded.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "eval/batch.hpp"

namespace sslkit::evaluate {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_generate(CLI::App& parent);  // scenario logs + truth (simulation issue)
Command add_serve(CLI::App& parent);     // live simulator on loopback (simulation issue)
Command add_vision(CLI::App& parent);    // score fusion output against truth (vision issue)
Command add_fit(CLI::App& parent);       // defence models from logs (evaluation issue)
Command add_run(CLI::App& parent);       // batch free-kick evaluation (evaluation issue)
Command add_merge(CLI::App& parent);     // merge --shard reports (evaluation issue)
Command add_learn_initial(CLI::App& parent);  // per-opponent initial actions (evaluation issue)
Command add_learn_routines(CLI::App& parent);  // per-opponent routine per zone (evaluation issue)

// The batch options run and learn-initial share (batch_options.cpp): --opponents, --rules,
// --restarts, --routines, --fast, --threads, --progress/--no-progress.
void add_batch_options(CLI::App& app, eval::BatchOptions& b, const char* fast_help);
// "a,b,c" -> {"a", "b", "c"}; "" -> {} (the learners' --candidates).
std::vector<std::string> split_list(const std::string& text);

}  // namespace sslkit::evaluate
