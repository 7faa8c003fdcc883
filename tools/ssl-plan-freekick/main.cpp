// ssl-plan-freekick: free kicks planned with MAXQ-OP over predefined routines.
// Thin main: options and wiring; the planner and the closed loop are in lib/plan.
#include <filesystem>
#include <string>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/signals.hpp"
#include "plan/controller.hpp"
#include "plan/stream_loop.hpp"

#ifndef SSLKIT_DATA_DIR
#define SSLKIT_DATA_DIR "data"
#endif

namespace {
constexpr const char* kExamples =
    "  ssl-vision-fuse --in udp://224.5.23.2:10006 --referee udp://224.5.23.1:10003 \\\n"
    "    | ssl-plan-freekick --team blue | ssl-radio --out serial:/dev/ttyACM0\n"
    "  ssl-plan-freekick --team yellow --rules div-b --opponent data/opponents/parsian-like.json \\\n"
    "    --in world.jsonl -o plan.jsonl\n"
    "  ssl-plan-freekick --team blue --in world.pb --format json -o - | jq 'select(.plan)'\n";
}

int main(int argc, char** argv) {
  sslkit::Tool tool(argc, argv, {"ssl-plan-freekick",
                                 "Plan our free kicks with MAXQ-OP over predefined routines (and defend theirs); "
                                 "world state and referee in, robot commands and plan records out",
                                 kExamples});
  auto& app = tool.app();
  std::string team, rules = "div-a", routines = std::string(SSLKIT_DATA_DIR) + "/routines/routines.json", opponent;
  sslkit::plan::StreamLoopOptions so;
  std::uint64_t seed = 1, choice_nodes = 40000, refine_nodes = 2500;
  int refine_top = 3;
  double play_timeout = 6.0, margin = 1.5;
  bool timing = false;
  app.add_option("--team", team, "our team")->required()->check(CLI::IsMember({"yellow", "blue"}));
  app.add_option("--in", so.in, "world-state + referee envelopes: -, FILE, udp://...")->capture_default_str();
  app.add_option("--referee", so.referee, "extra referee input (e.g. udp://224.5.23.1:10003)");
  app.add_option("-o,--out", so.out, "commands + plans: -, FILE, udp://...")->capture_default_str();
  app.add_option("--format", so.format, "output encoding: json | pb")->capture_default_str()->check(CLI::IsMember({"json", "pb"}));
  app.add_option("--routines", routines, "routine book (JSON)")->capture_default_str();
  const std::string default_opponent = std::string(SSLKIT_DATA_DIR) + "/learned/default.json";
  app.add_option("--opponent", opponent,
                 "per-opponent configuration (JSON); default: the shipped table for any opponent (" + default_opponent +
                     ", learn-routines --generic), default defence; none: no override at all");
  app.add_option("--rules", rules, "rule set: 2017 | div-a | div-b")->capture_default_str()->check(CLI::IsMember({"2017", "div-a", "div-b"}));
  app.add_option("--seed", seed, "seed of every random choice")->capture_default_str();
  app.add_option("--choice-nodes", choice_nodes, "search budget of the routine choice [nodes]")->capture_default_str()->check(CLI::Range(1, 100000000));
  app.add_option("--refine-nodes", refine_nodes, "search budget per frame [nodes]")->capture_default_str()->check(CLI::Range(1, 100000000));
  app.add_option("--refine-top", refine_top, "routines refined per frame")->capture_default_str()->check(CLI::Range(1, 60));
  app.add_option("--kick-margin", margin, "kick this long before the restart deadline [s]")->capture_default_str()->check(CLI::Range(0.0, 10.0));
  app.add_option("--play-timeout", play_timeout, "a play ends this long after the kick [s]")->capture_default_str()->check(CLI::Range(0.1, 60.0));
  app.add_flag("--timing", timing, "add think time to plan records (output no longer byte-identical)");

  return tool.run([&] {
    sslkit::install_signal_handlers();
    sslkit::plan::ControllerOptions co;
    co.team = team == "blue" ? ::BLUE : ::YELLOW;
    co.rules = *sslkit::RuleSet::named(rules);
    co.planner.seed = seed;
    co.choice_nodes = choice_nodes;
    co.refine_nodes = refine_nodes;
    co.refine_top = refine_top;
    co.play_timeout = play_timeout;
    co.timing = timing;
    co.planner.search.depth_routine = 2;
    co.planner.rule_options.deadline_margin = margin;
    auto book = sslkit::plan::RoutineBook::load(routines, co.rules);
    sslkit::plan::OpponentConfig opp;
    // Without a file for this opponent: which routine to play from each zone as learned against
    // five defensive styles (the search's own root choice scores well below it; BENCHMARKS.md).
    if (opponent.empty() && std::filesystem::exists(default_opponent)) opponent = default_opponent;
    if (!opponent.empty() && opponent != "none") opp = sslkit::plan::OpponentConfig::load(opponent);
    sslkit::plan::Controller controller(book, opp, co);
    return sslkit::plan::run_plan_stream(controller, so);
  });
}
