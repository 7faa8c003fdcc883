#pragma once
// Names the user types for referee commands, stages and log message types.
//
// Commands are the proto enum names (incl. the deprecated 10, 11, 14, 15 that old
// logs contain). A command name without its colour ("DIRECT_FREE") means either
// colour, or the colour of --team when one is given.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sslkit::logcut {

// Referee command values (ssl_gc_referee_message.proto, Referee.Command).
std::optional<int> parse_command(std::string_view name);
std::string command_name(int command);  // "COMMAND_<n>" for a value not in the enum
std::optional<int> parse_stage(std::string_view name);
std::string stage_name(int stage);

enum class Colour : std::uint8_t { kNone = 0, kYellow = 1, kBlue = 2 };
const char* colour_name(Colour c);  // "yellow", "blue", ""
// The team a command is for (DIRECT_FREE_YELLOW -> yellow); kNone for HALT, STOP, ...
Colour command_colour(int command);

// One entry of --command / --until.
struct CommandPattern {
  int command = -1;   // a literal command value, or -1 for a colour-less base
  int yellow = -1;    // base: the value for yellow (e.g. 8) ...
  int blue = -1;      // ... and for blue (9)
  // Matches a command; `team` is the colour of --team at that moment (kNone: any).
  bool matches(int cmd, Colour team, bool team_given) const;
};
// "DIRECT_FREE_YELLOW,STOP,DIRECT_FREE" (case-insensitive). Throws UsageError.
std::vector<CommandPattern> parse_command_list(std::string_view list);
bool matches_any(const std::vector<CommandPattern>& pats, int cmd, Colour team, bool team_given);

// "NORMAL_FIRST_HALF,PENALTY_SHOOTOUT" -> stage values. Throws UsageError.
std::vector<int> parse_stage_list(std::string_view list);

// Kinds of messages for --type and for statistics: the log message type values
// (0..6), plus, for stream envelopes whose payload has no log type, 100 + the
// envelope field number (world 113, plan 114, commands 116, feedback 117, truth 119).
constexpr int kKindWorld = 113, kKindPlan = 114, kKindCommands = 116, kKindFeedback = 117,
              kKindTruth = 119;
std::optional<int> parse_kind(std::string_view name);  // "vision", "referee", "3", ...
std::string kind_name(int kind);                       // "vision", ..., "type_<n>"
// "vision,referee" -> kinds. Throws UsageError.
std::vector<int> parse_kind_list(std::string_view list);

}  // namespace sslkit::logcut
