#include "logcut/referee_state.hpp"

#include <cctype>

#include "ssl_gc_referee_message.pb.h"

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
  // One message object per thread, reused: referee messages arrive at ~60 Hz.
  thread_local Referee msg;
  if (!msg.ParsePartialFromArray(payload.data(), static_cast<int>(payload.size()))) return u;
  if (!msg.has_command() && !msg.has_stage()) return u;  // not a referee message at all
  u.parsed = true;
  const int command = msg.command();
  const int stage = msg.stage();
  const std::uint32_t counter = msg.command_counter();
  u.new_command = !valid_ || command != command_ || counter != counter_;
  u.stage_changed = !valid_ || stage != stage_;
  const std::string& y = msg.yellow().name();
  const std::string& b = msg.blue().name();
  u.names_changed = !valid_ || y != yellow_ || b != blue_;
  if (valid_ && !u.names_changed) {
    u.yellow_goals = static_cast<int>(msg.yellow().score()) - static_cast<int>(yellow_score_);
    u.blue_goals = static_cast<int>(msg.blue().score()) - static_cast<int>(blue_score_);
  }
  command_ = command;
  stage_ = stage;
  counter_ = counter;
  if (u.names_changed) {
    yellow_ = y;
    blue_ = b;
  }
  yellow_score_ = msg.yellow().score();
  blue_score_ = msg.blue().score();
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
