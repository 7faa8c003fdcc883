#pragma once
// Common command-line behaviour for every tool (one place, as DESIGN.md asks):
// --help with examples, --version, exit codes 0 / 1 (runtime or data error) /
// 2 (usage), `TOOL: error: WHAT (WHERE)`, a quiet exit when the downstream pipe
// closes, SIGINT/SIGTERM as a clean stop, progress only on a terminal.
//
//   int main(int argc, char** argv) {
//     sslkit::Tool tool(argc, argv, {"ssl-logcut", "Slice SSL log files", kExamples});
//     auto* cut = tool.app().add_subcommand("cut", "...");
//     ...
//     return tool.run([&] { ... });   // parse, then the body; exceptions become exit codes
//   }
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace sslkit {

enum ExitCode : int { kExitOk = 0, kExitFailure = 1, kExitUsage = 2 };

struct ToolInfo {
  std::string name;      // default tool name (argv[0] wins)
  std::string summary;   // one line
  std::string examples;  // shown after the options in --help
};

class Tool {
 public:
  Tool(int argc, char** argv, ToolInfo info);
  CLI::App& app() { return app_; }
  const std::string& name() const;

  // Parses the command line and runs the body. Returns the process exit code:
  // the body's return value, 2 for a UsageError or a CLI11 error, 1 for any other
  // error, 0 when the downstream pipe closed.
  int run(const std::function<int()>& body);

  // Adds --progress/--no-progress; both override terminal detection.
  void add_progress_flags(CLI::App& app);

 private:
  int argc_;
  char** argv_;
  ToolInfo info_;
  CLI::App app_;
};

// For a capability not built yet: says so and returns exit 2. Used by --help text
// and by the body, so no tool pretends.
int not_implemented(const std::string& what);

}  // namespace sslkit
