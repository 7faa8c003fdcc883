// ssl-evaluate vision: score a fusion output against simulator truth. Not built yet: it says so and exits 2.
#include "commands.hpp"
#include "core/cli.hpp"

namespace sslkit::evaluate {

Command add_vision(CLI::App& parent) {
  Command c;
  c.app = parent.add_subcommand("vision", "score a fusion output against simulator truth (not implemented yet)");
  c.app->allow_extras();
  c.run = [] { return sslkit::not_implemented("ssl-evaluate vision"); };
  return c;
}

}  // namespace sslkit::evaluate
