#pragma once
// Diagnostics on stderr in the tools' one format, named from argv[0].
#include <string>
#include <string_view>

namespace sslkit {

void set_tool_name(std::string_view argv0);
const std::string& tool_name();

// `TOOL: warning: WHAT (WHERE)`; counts towards warning_count().
void warn(std::string_view what, std::string_view where = {});
// `TOOL: error: WHAT (WHERE)`; does not exit.
void print_error(std::string_view what, std::string_view where = {});
// `TOOL: note: WHAT`.
void note(std::string_view what);
unsigned long warning_count();

}  // namespace sslkit
