#include "logcut/names.hpp"

#include <algorithm>
#include <cctype>

#include "core/error.hpp"
#include "io/log_record.hpp"
#include "ssl_gc_referee_message.pb.h"

namespace sslkit::logcut {
namespace {

std::string upper(std::string_view s) {
  std::string r(s);
  for (auto& c : r) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return r;
}

std::vector<std::string> split(std::string_view list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t comma = list.find(',', start);
    if (comma == std::string_view::npos) comma = list.size();
    std::string_view item = list.substr(start, comma - start);
    while (!item.empty() && std::isspace(static_cast<unsigned char>(item.front()))) item.remove_prefix(1);
    while (!item.empty() && std::isspace(static_cast<unsigned char>(item.back()))) item.remove_suffix(1);
    if (!item.empty()) out.emplace_back(item);
    start = comma + 1;
  }
  return out;
}

// Colour-less bases and their (yellow, blue) values.
struct Base {
  const char* name;
  int yellow, blue;
};
constexpr Base kBases[] = {
    {"PREPARE_KICKOFF", 4, 5}, {"PREPARE_PENALTY", 6, 7}, {"DIRECT_FREE", 8, 9},
    {"INDIRECT_FREE", 10, 11}, {"TIMEOUT", 12, 13},        {"GOAL", 14, 15},
    {"BALL_PLACEMENT", 16, 17},
};

}  // namespace

std::optional<int> parse_command(std::string_view name) {
  Referee::Command c;
  if (Referee::Command_Parse(upper(name), &c)) return static_cast<int>(c);
  return std::nullopt;
}

std::string command_name(int command) {
  if (Referee::Command_IsValid(command))
    return Referee::Command_Name(static_cast<Referee::Command>(command));
  return "COMMAND_" + std::to_string(command);
}

std::optional<int> parse_stage(std::string_view name) {
  Referee::Stage s;
  if (Referee::Stage_Parse(upper(name), &s)) return static_cast<int>(s);
  return std::nullopt;
}

std::string stage_name(int stage) {
  if (Referee::Stage_IsValid(stage)) return Referee::Stage_Name(static_cast<Referee::Stage>(stage));
  return "STAGE_" + std::to_string(stage);
}

const char* colour_name(Colour c) {
  switch (c) {
    case Colour::kYellow: return "yellow";
    case Colour::kBlue: return "blue";
    default: return "";
  }
}

Colour command_colour(int command) {
  for (const auto& b : kBases) {
    if (command == b.yellow) return Colour::kYellow;
    if (command == b.blue) return Colour::kBlue;
  }
  return Colour::kNone;
}

bool CommandPattern::matches(int cmd, Colour team, bool team_given) const {
  if (command >= 0) return cmd == command;
  if (!team_given) return cmd == yellow || cmd == blue;
  if (team == Colour::kYellow) return cmd == yellow;
  if (team == Colour::kBlue) return cmd == blue;
  return false;  // --team given but not playing: none of its commands
}

bool matches_any(const std::vector<CommandPattern>& pats, int cmd, Colour team, bool team_given) {
  return std::any_of(pats.begin(), pats.end(),
                     [&](const CommandPattern& p) { return p.matches(cmd, team, team_given); });
}

std::vector<CommandPattern> parse_command_list(std::string_view list) {
  std::vector<CommandPattern> out;
  for (const auto& item : split(list)) {
    CommandPattern p;
    std::string u = upper(item);
    if (auto c = parse_command(u)) {
      p.command = *c;
    } else if (auto it = std::find_if(std::begin(kBases), std::end(kBases),
                                      [&](const Base& b) { return u == b.name; });
               it != std::end(kBases)) {
      p.yellow = it->yellow;
      p.blue = it->blue;
    } else if (!u.empty() && std::all_of(u.begin(), u.end(), ::isdigit) && u.size() < 4) {
      p.command = std::stoi(u);
    } else {
      throw UsageError("unknown referee command '" + item +
                       "' (use a Referee.Command name such as DIRECT_FREE_YELLOW, STOP, or a "
                       "colour-less one such as DIRECT_FREE)");
    }
    out.push_back(p);
  }
  if (out.empty()) throw UsageError("empty command list");
  return out;
}

std::vector<int> parse_stage_list(std::string_view list) {
  std::vector<int> out;
  for (const auto& item : split(list)) {
    auto s = parse_stage(item);
    if (!s) throw UsageError("unknown stage '" + item + "' (use a Referee.Stage name such as NORMAL_FIRST_HALF)");
    out.push_back(*s);
  }
  if (out.empty()) throw UsageError("empty stage list");
  return out;
}

namespace {
struct KindName {
  const char* name;
  int kind;
};
constexpr KindName kKinds[] = {
    {"blank", static_cast<int>(LogType::kBlank)},
    {"unknown", static_cast<int>(LogType::kUnknown)},
    {"legacy", static_cast<int>(LogType::kVision2010)},
    {"referee", static_cast<int>(LogType::kRefbox2013)},
    {"vision", static_cast<int>(LogType::kVision2014)},
    {"tracker", static_cast<int>(LogType::kTracker2020)},
    {"index", static_cast<int>(LogType::kIndex2021)},
    {"world", kKindWorld},
    {"plan", kKindPlan},
    {"commands", kKindCommands},
    {"feedback", kKindFeedback},
    {"truth", kKindTruth},
};
}  // namespace

std::optional<int> parse_kind(std::string_view name) {
  std::string l(name);
  for (auto& c : l) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const auto& k : kKinds)
    if (l == k.name) return k.kind;
  if (l == "tracked") return static_cast<int>(LogType::kTracker2020);
  if (!l.empty() && l.size() < 10 && std::all_of(l.begin(), l.end(), ::isdigit)) return std::stoi(l);
  return std::nullopt;
}

std::string kind_name(int kind) {
  for (const auto& k : kKinds)
    if (kind == k.kind) return k.name;
  return "type_" + std::to_string(kind);
}

std::vector<int> parse_kind_list(std::string_view list) {
  std::vector<int> out;
  for (const auto& item : split(list)) {
    auto k = parse_kind(item);
    if (!k)
      throw UsageError("unknown message type '" + item +
                       "' (use vision, referee, tracker, legacy, index, blank, unknown, world, "
                       "plan, commands, feedback, truth or a log type number)");
    out.push_back(*k);
  }
  if (out.empty()) throw UsageError("empty type list");
  return out;
}

}  // namespace sslkit::logcut
