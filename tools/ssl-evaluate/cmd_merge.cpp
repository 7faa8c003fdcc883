// ssl-evaluate merge: merge sharded evaluation reports. Not built yet: it says so and exits 2.
#include "commands.hpp"
#include "core/cli.hpp"

namespace sslkit::evaluate {

Command add_merge(CLI::App& parent) {
  Command c;
  c.app = parent.add_subcommand("merge", "merge sharded evaluation reports (not implemented yet)");
  c.app->allow_extras();
  c.run = [] { return sslkit::not_implemented("ssl-evaluate merge"); };
  return c;
}

}  // namespace sslkit::evaluate
