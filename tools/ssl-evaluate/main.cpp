// ssl-evaluate: simulate and evaluate free kicks; the subcommands live in cmd_*.cpp.
#include <vector>

#include "commands.hpp"
#include "core/cli.hpp"

namespace {
constexpr const char* kExamples =
    "  ssl-evaluate generate --scenario free-kick --seed 7 -o kick.log.gz --truth kick.truth.jsonl\n"
    "  ssl-evaluate serve --realtime\n"
    "  ssl-evaluate vision world.jsonl kick.truth.jsonl\n"
    "  ssl-evaluate run --kicks 200 --seed 7 --json report.json\n"
    "  ssl-evaluate learn-initial --fast --kicks 200 --seed 1 -o learned/\n"
    "  ssl-evaluate learn-routines --fast --kicks 200 --seed 4 -o learned/\n";
}

int main(int argc, char** argv) {
  using namespace sslkit::evaluate;
  sslkit::Tool tool(argc, argv,
                    {"ssl-evaluate", "Simulate SSL matches and evaluate free kicks", kExamples});
  auto& app = tool.app();
  app.require_subcommand(1);
  std::vector<Command> commands = {add_generate(app), add_serve(app), add_vision(app),
                                   add_fit(app),      add_run(app),   add_merge(app),
                                   add_learn_initial(app), add_learn_routines(app)};
  return tool.run([&] {
    for (auto& c : commands)
      if (c.app->parsed()) return c.run();
    return 2;
  });
}
