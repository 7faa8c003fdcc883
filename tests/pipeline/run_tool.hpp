#pragma once
// Runs a tool binary from build/bin with arguments and optional stdin; captures
// stdout, stderr and the exit status. For pipeline tests only.
#include <string>
#include <vector>

namespace sslkit::testing {

struct ToolResult {
  int status = -1;  // exit status, or 128+signal
  std::string out;
  std::string err;
};

// `tool` is a name in SSLKIT_TOOLS_DIR; `input` is written to its stdin.
ToolResult run_tool(const std::string& tool, const std::vector<std::string>& args,
                    const std::string& input = {});

}  // namespace sslkit::testing
