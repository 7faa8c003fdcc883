#include "core/cli.hpp"

#include <cerrno>
#include <cstring>
#include <exception>
#include <iostream>

#include "core/diag.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/signals.hpp"
#include "sslkit/version.hpp"

namespace sslkit {

Tool::Tool(int argc, char** argv, ToolInfo info)
    : argc_(argc), argv_(argv), info_(std::move(info)), app_(info_.summary, info_.name) {
  set_tool_name(argc > 0 && argv[0] ? argv[0] : info_.name);
  app_.name(tool_name());
  app_.set_version_flag("--version", tool_name() + " (sslkit) " + kVersion + "\n");
  if (!info_.examples.empty()) app_.footer("Examples:\n" + info_.examples);
  app_.get_formatter()->column_width(34);
  install_signal_handlers();
}

const std::string& Tool::name() const { return tool_name(); }

void Tool::add_progress_flags(CLI::App& app) {
  app.add_flag_callback("--progress", [] { Progress::force(true); },
                        "Show progress even when stderr is not a terminal");
  app.add_flag_callback("--no-progress", [] { Progress::force(false); }, "Never show progress");
}

int Tool::run(const std::function<int()>& body) {
  try {
    app_.parse(argc_, argv_);
  } catch (const CLI::CallForHelp& e) {
    return app_.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app_.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app_.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(e.what());
    std::cerr << "Run '" << tool_name() << " --help' for usage.\n";
    return kExitUsage;
  } catch (const UsageError& e) {
    print_error(e.message());
    return kExitUsage;
  }
  try {
    int rc = body();
    std::cout.flush();
    if (!std::cout && errno == EPIPE) return kExitOk;
    return rc;
  } catch (const BrokenPipe&) {
    return kExitOk;
  } catch (const UsageError& e) {
    print_error(e.message());
    return kExitUsage;
  } catch (const Error& e) {
    print_error(e.message());
    return kExitFailure;
  } catch (const std::bad_alloc&) {
    print_error("out of memory");
    return kExitFailure;
  } catch (const std::exception& e) {
    print_error(e.what());
    return kExitFailure;
  }
}

int not_implemented(const std::string& what) {
  print_error(what + " is not implemented yet in this version of sslkit");
  return kExitUsage;
}

}  // namespace sslkit
