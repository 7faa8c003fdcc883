// ssl-evaluate serve: run a live simulator on loopback. Not built yet: it says so and exits 2.
#include "commands.hpp"
#include "core/cli.hpp"

namespace sslkit::evaluate {

Command add_serve(CLI::App& parent) {
  Command c;
  c.app = parent.add_subcommand("serve", "run a live simulator on loopback (not implemented yet)");
  c.app->allow_extras();
  c.run = [] { return sslkit::not_implemented("ssl-evaluate serve"); };
  return c;
}

}  // namespace sslkit::evaluate
