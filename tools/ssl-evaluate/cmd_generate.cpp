// ssl-evaluate generate: write scenario logs with truth. Not built yet: it says so and exits 2.
#include "commands.hpp"
#include "core/cli.hpp"

namespace sslkit::evaluate {

Command add_generate(CLI::App& parent) {
  Command c;
  c.app = parent.add_subcommand("generate", "write scenario logs with truth (not implemented yet)");
  c.app->allow_extras();
  c.run = [] { return sslkit::not_implemented("ssl-evaluate generate"); };
  return c;
}

}  // namespace sslkit::evaluate
