#include "plan/defense.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace sslkit::plan {

const char* defense_role_name(DefenseRole r) {
  switch (r) {
    case DefenseRole::kGoalie: return "goalie";
    case DefenseRole::kBlocker: return "blocker";
    case DefenseRole::kWall: return "wall";
    case DefenseRole::kMarker: return "marker";
    case DefenseRole::kZonal: return "zonal";
  }
  return "?";
}

namespace {

bool legal_spot(const Vec2& p, const DefenseInput& in, bool goalie) {
  const Field& f = in.field;
  const double r = f.max_robot_radius;
  if (std::abs(p.x()) > f.half_length() - r + 1e-9 || std::abs(p.y()) > f.half_width() - r + 1e-9) return false;
  if (!goalie && f.in_defense_area(p, -1, r)) return false;
  return (p - in.ball).norm() >= in.keep_out;
}

// Out of our defence area (except the goalie) and inside the field, ignoring the ball.
Vec2 out_of_area(Vec2 p, const DefenseInput& in, bool goalie) {
  const Field& f = in.field;
  const double r = f.max_robot_radius;
  p.x() = std::clamp(p.x(), -f.half_length() + r, f.half_length() - r);
  p.y() = std::clamp(p.y(), -f.half_width() + r, f.half_width() - r);
  if (!goalie && f.in_defense_area(p, -1, r)) {
    if (f.defense_shape == DefenseAreaShape::kRectangle) {
      // Push straight out of the area's front (x), or sideways if that is shorter.
      double front = -f.half_length() + f.penalty_area_depth + r + 0.02;
      double side = f.penalty_area_width / 2 + r + 0.02;
      if (front - p.x() < side - std::abs(p.y())) p.x() = front;
      else p.y() = (p.y() >= 0 ? 1 : -1) * side;
    } else {
      // 2017 quarter circles: push radially from the nearest arc centre.
      double cy = std::clamp(p.y(), -f.defense_stretch / 2, f.defense_stretch / 2);
      Vec2 c(-f.half_length(), cy);
      Vec2 d = p - c;
      double n = d.norm();
      p = c + (n > 1e-9 ? d / n : Vec2(1, 0)) * (f.penalty_area_depth + r + 0.02);
    }
  }
  return p;
}

// The legal spot nearest to p: out of the keep-out circle, inside the field, out of our area
// unless goalie. When the circle and the area conflict, search around the ball.
Vec2 legalise(Vec2 p, const DefenseInput& in, bool goalie) {
  p = out_of_area(p, in, goalie);
  if (legal_spot(p, in, goalie)) return p;
  Vec2 d = p - in.ball;
  double base = d.norm() > 1e-9 ? angle_of(d) : kPi;
  for (double rad = in.keep_out + 1e-3; rad < in.keep_out + 3.0; rad += 0.1) {
    for (int k = 0; k <= 36; ++k) {
      // 0, +10, -10, +20, ... degrees from the wanted direction.
      double off = ((k + 1) / 2) * (kPi / 18) * (k % 2 ? 1 : -1);
      Vec2 c = in.ball + unit(base + off) * rad;
      if (legal_spot(c, in, goalie)) return c;
    }
  }
  return p;  // no legal spot within 3 m of the circle (cannot happen on a real field)
}

}  // namespace

std::vector<DefensePosition> defense_positions(const DefenseSetup& d, const DefenseInput& in, int n_robots) {
  std::vector<DefensePosition> out;
  const Field& f = in.field;
  const Vec2 goal(-f.half_length(), 0);
  auto full = [&] { return static_cast<int>(out.size()) >= n_robots; };
  auto add = [&](Vec2 p, DefenseRole role, int marks = -1) {
    if (full()) return;
    out.push_back({legalise(p, in, role == DefenseRole::kGoalie), role, marks});
  };
  // Goalie: on the bisector of the angle post-ball-post, `depth` from where it meets the goal
  // line (angle bisector theorem: it splits the mouth in the ratio of the post distances).
  if (d.goalie.enabled) {
    Vec2 p1(-f.half_length(), f.goal_width / 2), p2(-f.half_length(), -f.goal_width / 2);
    double d1 = (p1 - in.ball).norm(), d2 = (p2 - in.ball).norm();
    Vec2 on_line = d1 + d2 > 1e-9 ? Vec2(p2 + (p1 - p2) * (d2 / (d1 + d2))) : goal;
    Vec2 dir = (in.ball - on_line).norm() > 1e-9 ? Vec2((in.ball - on_line).normalized()) : Vec2(1, 0);
    if (dir.x() < 0.05) dir = Vec2(1, 0);  // ball behind the goal line: stay in front
    add(on_line + dir * d.goalie.depth, DefenseRole::kGoalie);
  }
  const Vec2 to_goal = (goal - in.ball).norm() > 1e-9 ? Vec2((goal - in.ball).normalized()) : Vec2(-1, 0);
  for (const auto& bl : d.blockers)
    add(in.ball + rotate(to_goal, bl.angle) * std::max(bl.distance, in.keep_out), DefenseRole::kBlocker);
  if (d.wall.count > 0) {
    // Where the ball-goal line meets the (grown) defence area: walk from the goal to the ball.
    double grow = d.wall.offset + f.max_robot_radius;
    Vec2 c = goal;
    for (double s = 0; s < (in.ball - goal).norm(); s += 0.02) {
      c = goal - to_goal * s;
      if (!f.in_defense_area(c, -1, grow)) break;
    }
    Vec2 across(-to_goal.y(), to_goal.x());
    for (int i = 0; i < d.wall.count; ++i) {
      double off = (i - (d.wall.count - 1) / 2.0) * d.wall.spacing;
      add(c + across * off, DefenseRole::kWall);
    }
  }
  if (d.marking.count > 0 && !in.attackers.empty()) {
    // Rank attackers; the one at the ball is the kicker and is not marked.
    std::vector<int> idx;
    for (std::size_t i = 0; i < in.attackers.size(); ++i)
      if ((in.attackers[i] - in.ball).norm() > 0.3) idx.push_back(static_cast<int>(i));
    auto key = [&](int i) {
      const Vec2& a = in.attackers[static_cast<std::size_t>(i)];
      return d.marking.rule == "nearest" ? (a - in.ball).norm() : (a - goal).norm();
    };
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return key(a) < key(b); });
    for (int m = 0; m < d.marking.count && m < static_cast<int>(idx.size()); ++m) {
      const Vec2& a = in.attackers[static_cast<std::size_t>(idx[static_cast<std::size_t>(m)])];
      Vec2 g = goal - a;
      Vec2 dir = g.norm() > 1e-9 ? Vec2(g.normalized()) : Vec2(-1, 0);
      add(a + dir * d.marking.goal_side, DefenseRole::kMarker, idx[static_cast<std::size_t>(m)]);
    }
  }
  // Zonal points fill the rest, cycling if there are more robots than points.
  if (!d.zonal.empty()) {
    for (std::size_t i = 0; !full() && i < 4 * d.zonal.size() + 22; ++i) {
      const auto& z = d.zonal[i % d.zonal.size()];
      Vec2 p = z.base + z.gain.cwiseProduct(in.ball);
      if (i >= d.zonal.size()) p.y() += 0.25 * static_cast<double>(i / d.zonal.size());  // spread repeats
      add(p, DefenseRole::kZonal);
    }
  }
  return out;
}

std::vector<int> assign_positions(const std::vector<Vec2>& robots, const std::vector<Vec2>& positions) {
  std::vector<int> of_robot(robots.size(), -1);
  std::vector<bool> taken(positions.size(), false);
  // Positions in priority order (goalie, blockers, ... first), each to the nearest free robot.
  for (std::size_t p = 0; p < positions.size(); ++p) {
    int best = -1;
    double bd = 1e18;
    for (std::size_t r = 0; r < robots.size(); ++r) {
      if (of_robot[r] >= 0) continue;
      double dd = (robots[r] - positions[p]).squaredNorm();
      if (dd < bd) bd = dd, best = static_cast<int>(r);
    }
    if (best < 0) break;
    of_robot[static_cast<std::size_t>(best)] = static_cast<int>(p);
    taken[p] = true;
  }
  return of_robot;
}

namespace {
using nlohmann::json;
double num(const json& j, const char* key, double dflt, const std::string& where, double lo, double hi) {
  if (!j.contains(key)) return dflt;
  if (!j[key].is_number()) throw DataError(std::string("expected a number"), where + "." + key);
  double v = j[key].get<double>();
  if (!(v >= lo && v <= hi))
    throw DataError("out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", where + "." + key);
  return v;
}
Vec2 vec(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    throw DataError("expected [x, y]", where);
  return {j[0].get<double>(), j[1].get<double>()};
}
void only_keys(const json& j, std::initializer_list<const char*> keys, const std::string& where) {
  if (!j.is_object()) throw DataError("expected an object", where);
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (const char* k : keys) ok |= it.key() == k;
    if (!ok) throw DataError("unknown field '" + it.key() + "'", where);
  }
}
}  // namespace

DefenseSetup DefenseSetup::from_json(const json& j, const std::string& where) {
  DefenseSetup d;
  only_keys(j, {"goalie", "blockers", "wall", "marking", "zonal", "reaction"}, where);
  if (j.contains("goalie")) {
    const json& g = j["goalie"];
    only_keys(g, {"enabled", "depth"}, where + ".goalie");
    if (g.contains("enabled")) {
      if (!g["enabled"].is_boolean()) throw DataError("expected true or false", where + ".goalie.enabled");
      d.goalie.enabled = g["enabled"].get<bool>();
    }
    d.goalie.depth = num(g, "depth", d.goalie.depth, where + ".goalie", 0, 2);
  }
  if (j.contains("blockers")) {
    if (!j["blockers"].is_array()) throw DataError("expected an array", where + ".blockers");
    d.blockers.clear();
    for (std::size_t i = 0; i < j["blockers"].size(); ++i) {
      std::string w = where + ".blockers[" + std::to_string(i) + "]";
      const json& b = j["blockers"][i];
      only_keys(b, {"distance", "angle"}, w);
      d.blockers.push_back({num(b, "distance", 0.65, w, 0, 5), num(b, "angle", 0, w, -3.2, 3.2)});
    }
  }
  if (j.contains("wall")) {
    const json& w = j["wall"];
    only_keys(w, {"count", "spacing", "offset"}, where + ".wall");
    d.wall.count = static_cast<int>(num(w, "count", 0, where + ".wall", 0, 11));
    d.wall.spacing = num(w, "spacing", d.wall.spacing, where + ".wall", 0.05, 2);
    d.wall.offset = num(w, "offset", d.wall.offset, where + ".wall", 0, 2);
  }
  if (j.contains("marking")) {
    const json& m = j["marking"];
    only_keys(m, {"count", "rule", "goal_side"}, where + ".marking");
    d.marking.count = static_cast<int>(num(m, "count", d.marking.count, where + ".marking", 0, 11));
    d.marking.goal_side = num(m, "goal_side", d.marking.goal_side, where + ".marking", 0, 3);
    if (m.contains("rule")) {
      if (!m["rule"].is_string()) throw DataError("expected a string", where + ".marking.rule");
      d.marking.rule = m["rule"].get<std::string>();
      if (d.marking.rule != "dangerous" && d.marking.rule != "nearest")
        throw DataError("unknown rule '" + d.marking.rule + "' (dangerous, nearest)", where + ".marking.rule");
    }
  }
  if (j.contains("zonal")) {
    if (!j["zonal"].is_array()) throw DataError("expected an array", where + ".zonal");
    d.zonal.clear();
    for (std::size_t i = 0; i < j["zonal"].size(); ++i) {
      std::string w = where + ".zonal[" + std::to_string(i) + "]";
      const json& z = j["zonal"][i];
      only_keys(z, {"base", "gain"}, w);
      if (!z.contains("base")) throw DataError("missing field", w + ".base");
      Zonal zz{vec(z["base"], w + ".base"), z.contains("gain") ? vec(z["gain"], w + ".gain") : Vec2::Zero()};
      d.zonal.push_back(zz);
    }
  }
  if (j.contains("reaction")) {
    const json& r = j["reaction"];
    only_keys(r, {"delay", "acc", "vel", "chase"}, where + ".reaction");
    d.reaction.delay = num(r, "delay", d.reaction.delay, where + ".reaction", 0, 3);
    d.reaction.acc = num(r, "acc", d.reaction.acc, where + ".reaction", 0.1, 20);
    d.reaction.vel = num(r, "vel", d.reaction.vel, where + ".reaction", 0.1, 10);
    if (r.contains("chase")) {
      if (!r["chase"].is_string()) throw DataError("expected a string", where + ".reaction.chase");
      d.reaction.chase = r["chase"].get<std::string>();
      if (d.reaction.chase != "ball" && d.reaction.chase != "receiver" && d.reaction.chase != "hold")
        throw DataError("unknown chase '" + d.reaction.chase + "' (ball, receiver, hold)", where + ".reaction.chase");
    }
  }
  return d;
}

json DefenseSetup::to_json() const {
  json j;
  j["goalie"] = {{"enabled", goalie.enabled}, {"depth", goalie.depth}};
  j["blockers"] = json::array();
  for (const auto& b : blockers) j["blockers"].push_back({{"distance", b.distance}, {"angle", b.angle}});
  j["wall"] = {{"count", wall.count}, {"spacing", wall.spacing}, {"offset", wall.offset}};
  j["marking"] = {{"count", marking.count}, {"rule", marking.rule}, {"goal_side", marking.goal_side}};
  j["zonal"] = json::array();
  for (const auto& z : zonal)
    j["zonal"].push_back({{"base", {z.base.x(), z.base.y()}}, {"gain", {z.gain.x(), z.gain.y()}}});
  j["reaction"] = {{"delay", reaction.delay}, {"acc", reaction.acc}, {"vel", reaction.vel}, {"chase", reaction.chase}};
  return j;
}

}  // namespace sslkit::plan
