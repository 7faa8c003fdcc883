// ssl-evaluate run: evaluate free kicks in batch. Not built yet: it says so and exits 2.
#include "commands.hpp"
#include "core/cli.hpp"

namespace sslkit::evaluate {

Command add_run(CLI::App& parent) {
  Command c;
  c.app = parent.add_subcommand("run", "evaluate free kicks in batch (not implemented yet)");
  c.app->allow_extras();
  c.run = [] { return sslkit::not_implemented("ssl-evaluate run"); };
  return c;
}

}  // namespace sslkit::evaluate
