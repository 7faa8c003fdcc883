// Options shared by ssl-evaluate run, learn-initial and learn-routines: both play batches of kicks with
// lib/eval's runner, so the opponents, rules, restarts, routines, mode and threads read alike.
#include "commands.hpp"
#include "core/progress.hpp"

namespace sslkit::evaluate {

void add_batch_options(CLI::App& app, eval::BatchOptions& b, const char* fast_help) {
  app.add_option("--opponents", b.opponents,
                 "Defence models: files, directories of *.json, 'builtin' or 'builtin:NAME' "
                 "(default: the five built-in models)")
      ->type_name("DIR|FILE...");
  app.add_option("--rules", b.rules, "Rule set: 2017, div-a, div-b")->capture_default_str();
  app.add_option("--restarts", b.restarts, "Restart-position distribution (JSON; default: a realistic mix)")
      ->type_name("FILE")
      ->check(CLI::ExistingFile);
  app.add_option("--routines", b.routines, "Routine book for the planner (default: the built-in one)")
      ->type_name("FILE")
      ->check(CLI::ExistingFile);
  app.add_flag("--fast", b.fast, fast_help);
  app.add_option("--threads", b.threads, "Worker threads (0: all cores); results do not depend on it")
      ->capture_default_str();
  app.add_flag_callback("--progress", [] { sslkit::Progress::force(true); },
                        "Show progress even when stderr is not a terminal");
  app.add_flag_callback("--no-progress", [] { sslkit::Progress::force(false); }, "Never show progress");
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::size_t start = 0;
  for (;;) {
    auto comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace sslkit::evaluate
