#include "logcut/referee_state.hpp"

#include <cctype>

#include "logcut/wire.hpp"

namespace sslkit::logcut {
namespace {
bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}
}  // namespace

RefereeUpdate RefereeState::update(std::string_view payload) {
  RefereeUpdate u;
  const RefereeScan m = scan_referee(payload);
  if (!m.ok) return u;  // not a referee message at all
  u.parsed = true;
  u.new_command = !valid_ || m.command != command_ || m.command_counter != counter_;
  u.stage_changed = !valid_ || m.stage != stage_;
  u.names_changed = !valid_ || m.yellow_name != yellow_ || m.blue_name != blue_;
  if (valid_ && !u.names_changed) {
    u.yellow_goals = static_cast<int>(m.yellow_score) - static_cast<int>(yellow_score_);
    u.blue_goals = static_cast<int>(m.blue_score) - static_cast<int>(blue_score_);
  }
  command_ = m.command;
  stage_ = m.stage;
  counter_ = m.command_counter;
  if (u.names_changed) {
    yellow_.assign(m.yellow_name);
    blue_.assign(m.blue_name);
  }
  yellow_score_ = m.yellow_score;
  blue_score_ = m.blue_score;
  valid_ = true;
  return u;
}

Colour RefereeState::colour_of(std::string_view team) const {
  if (!valid_) return Colour::kNone;
  if (iequal(team, yellow_)) return Colour::kYellow;
  if (iequal(team, blue_)) return Colour::kBlue;
  return Colour::kNone;
}

const std::string& RefereeState::name_of(Colour c) const {
  static const std::string kEmpty;
  return c == Colour::kYellow ? yellow_ : c == Colour::kBlue ? blue_ : kEmpty;
}

}  // namespace sslkit::logcut
