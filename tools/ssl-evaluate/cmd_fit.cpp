// ssl-evaluate fit: fit an opponent defence model from logs. Not built yet: it says so and exits 2.
#include "commands.hpp"
#include "core/cli.hpp"

namespace sslkit::evaluate {

Command add_fit(CLI::App& parent) {
  Command c;
  c.app = parent.add_subcommand("fit", "fit an opponent defence model from logs (not implemented yet)");
  c.app->allow_extras();
  c.run = [] { return sslkit::not_implemented("ssl-evaluate fit"); };
  return c;
}

}  // namespace sslkit::evaluate
