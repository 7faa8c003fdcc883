#include "plan/formation.hpp"

#include <algorithm>
#include <cstdio>

namespace sslkit::plan {

std::string Formation::key() const {
  char buf[48];
  std::snprintf(buf, sizeof buf, "b%d-m%d-w%d%s", blockers, markers, wall, deep_goalie ? "-deep" : "");
  return buf;
}

Formation observe_formation(const FkState& s, const Field& f, const FormationParams& p) {
  Formation out;
  const Vec2 goal(f.half_length(), 0.0);
  auto nearest = [](const auto& robots, int n, const Vec2& to) {
    int best = -1;
    double d = 1e18;
    for (int i = 0; i < n; ++i) {
      double x = (robots[static_cast<std::size_t>(i)].pos - to).squaredNorm();
      if (x < d) d = x, best = i;
    }
    return best;
  };
  const int goalie = nearest(s.theirs, s.n_theirs, goal);
  const int kicker = s.place_kicker >= 0 ? s.place_kicker : nearest(s.ours, s.n_ours, s.ball);
  for (int j = 0; j < s.n_theirs; ++j) {
    const Vec2& q = s.theirs[static_cast<std::size_t>(j)].pos;
    if (j == goalie) {
      out.deep_goalie = (q - goal).norm() < p.deep_goalie;
      continue;
    }
    if ((q - s.ball).norm() < p.blocker_radius) {
      ++out.blockers;
    } else if ((q - goal).norm() < f.penalty_area_depth + p.wall_margin) {
      ++out.wall;
    } else {
      for (int i = 0; i < s.n_ours; ++i)
        if (i != kicker && (s.ours[static_cast<std::size_t>(i)].pos - q).norm() < p.marker_radius) {
          ++out.markers;
          break;
        }
    }
  }
  out.blockers = std::min(out.blockers, p.cap);
  out.markers = std::min(out.markers, p.cap);
  out.wall = std::min(out.wall, p.cap);
  return out;
}

}  // namespace sslkit::plan
