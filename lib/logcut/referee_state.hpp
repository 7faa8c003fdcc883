#pragma once
// The referee state as a log unfolds: current stage and command, team names and
// colours, scores. Shared by the cutter (triggers, --stage, --team) and `info`.
#include <cstdint>
#include <string>
#include <string_view>

#include "logcut/names.hpp"

namespace sslkit::logcut {

struct RefereeUpdate {
  bool parsed = false;         // the payload was a Referee message
  bool new_command = false;    // first message, or command / command_counter changed
  bool stage_changed = false;  // first message, or stage changed
  bool names_changed = false;  // first message, or a team name changed
  int yellow_goals = 0;        // score change since the previous message (may be < 0)
  int blue_goals = 0;
};

class RefereeState {
 public:
  // Parses a Referee payload (leniently: missing required fields are tolerated).
  RefereeUpdate update(std::string_view payload);

  bool valid() const { return valid_; }
  int stage() const { return stage_; }
  int command() const { return command_; }
  std::uint32_t command_counter() const { return counter_; }
  const std::string& yellow_name() const { return yellow_; }
  const std::string& blue_name() const { return blue_; }
  std::uint32_t yellow_score() const { return yellow_score_; }
  std::uint32_t blue_score() const { return blue_score_; }
  // The colour a team plays now (name compared case-insensitively); kNone if neither.
  Colour colour_of(std::string_view team) const;
  const std::string& name_of(Colour c) const;

 private:
  bool valid_ = false;
  int stage_ = -1;
  int command_ = -1;
  std::uint32_t counter_ = 0;
  std::string yellow_, blue_;
  std::uint32_t yellow_score_ = 0, blue_score_ = 0;
};

}  // namespace sslkit::logcut
