#include "core/diag.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

#include "core/error.hpp"

namespace sslkit {
namespace {
std::string g_tool = "sslkit";
std::atomic<unsigned long> g_warnings{0};
std::mutex g_mutex;

void emit(std::string_view level, std::string_view what, std::string_view where) {
  std::lock_guard<std::mutex> lock(g_mutex);
  std::string line = g_tool;
  line += ": ";
  line += level;
  line += ": ";
  line += what;
  if (!where.empty()) {
    line += " (";
    line += where;
    line += ")";
  }
  line += "\n";
  std::fputs(line.c_str(), stderr);
}
}  // namespace

std::string Error::message() const {
  if (where_.empty()) return what();
  return std::string(what()) + " (" + where_ + ")";
}

void set_tool_name(std::string_view argv0) {
  auto slash = argv0.rfind('/');
  g_tool = std::string(slash == std::string_view::npos ? argv0 : argv0.substr(slash + 1));
}
const std::string& tool_name() { return g_tool; }

void warn(std::string_view what, std::string_view where) {
  ++g_warnings;
  emit("warning", what, where);
}
void print_error(std::string_view what, std::string_view where) { emit("error", what, where); }
void note(std::string_view what) { emit("note", what, {}); }
unsigned long warning_count() { return g_warnings.load(); }

}  // namespace sslkit
