#pragma once
// Shared scenarios for the free-kick tests (attacking frame: we attack +x).
#include <algorithm>
#include <string>
#include <vector>

#include "geom/rules.hpp"
#include "plan/freekick_planner.hpp"
#include "ssl_gc_referee_message.pb.h"

namespace fk_test {

inline std::string routines_path() { return std::string(SSLKIT_SOURCE_DIR) + "/data/routines/routines.json"; }

inline sslkit::plan::Robot bot(double x, double y, std::uint32_t id, double theta = 0) {
  sslkit::plan::Robot r;
  r.pos = {x, y};
  r.id = id;
  r.theta = theta;
  return r;
}

// A Div B corner kick from near the +y corner: goalie 0, place kicker 1 at the ball.
inline sslkit::plan::FkState corner_state(const sslkit::Field& f) {
  using namespace sslkit::plan;
  FkState s;
  double hl = f.half_length(), hw = f.half_width();
  s.ball = sslkit::Vec2(hl - 0.2, hw - 0.2);
  s.n_ours = 6;
  s.ours[0] = bot(-hl + 0.2, 0, 0);
  s.ours[1] = bot(s.ball.x() + 0.1, s.ball.y() + 0.05, 1, sslkit::kPi);
  s.ours[2] = bot(hl - 2.5, 1.0, 2);
  s.ours[3] = bot(hl - 2.5, -1.0, 3);
  s.ours[4] = bot(hl - 3.5, 0.0, 4);
  s.ours[5] = bot(0.0, 0.0, 5);
  s.n_theirs = 6;
  s.theirs[0] = bot(hl - 0.2, 0.2, 0);
  s.theirs[1] = bot(hl - 1.4, 0.7, 1);
  s.theirs[2] = bot(hl - 1.4, -0.7, 2);
  s.theirs[3] = bot(s.ball.x() - 0.5, s.ball.y() - 0.45, 3);  // the ball blocker
  s.theirs[4] = bot(hl - 2.6, 0.0, 4);
  s.theirs[5] = bot(0.5, 1.5, 5);
  s.goalie_theirs = 0;
  s.holder = 1;
  s.place_kicker = 1;
  s.aim = sslkit::angle_of(sslkit::Vec2(hl - 1.5, 0) - s.ball);
  return s;
}

// The best race success among the first actions of every routine context that `pick` accepts
// (dom.prepare(s, ...) already called).
template <class Pick>
double best_first_action(const sslkit::plan::FreeKickDomain& dom, const sslkit::plan::FkState& s, Pick pick) {
  using namespace sslkit::plan;
  double best = 0;
  std::vector<Action> kids;
  for (std::size_t c = 0; c < dom.contexts().size(); ++c) {
    kids.clear();
    dom.children({kRoutine, FreeKickDomain::pack(kRoutine, static_cast<int>(c), 0)}, s, kids);
    for (const Action& a : kids)
      if (pick(a)) best = std::max(best, dom.race_of(a, s).p_success);
  }
  return best;
}

// Both teams' required TeamInfo fields (the message does not parse without them).
inline void fill_team_infos(Referee& ref, const std::string& name) {
  for (auto* ti : {ref.mutable_blue(), ref.mutable_yellow()}) {
    ti->set_name(name);
    ti->set_score(0);
    ti->set_red_cards(0);
    ti->set_yellow_cards(0);
    ti->set_timeouts(0);
    ti->set_timeout_time(0);
    ti->set_goalkeeper(0);
  }
}

}  // namespace fk_test
