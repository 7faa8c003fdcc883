#include "plan/routines.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/error.hpp"

namespace sslkit::plan {

const char* zone_name(Zone z) {
  switch (z) {
    case Zone::kCorner: return "corner";
    case Zone::kSide: return "side";
    case Zone::kCentral: return "central";
    case Zone::kOwnHalf: return "own-half";
  }
  return "?";
}

Zone classify_zone(const Vec2& ball, const Field& f) {
  if (ball.x() < 0) return Zone::kOwnHalf;
  // Corner: within 1.2 m of the goal line and outside the middle half of the width.
  if (ball.x() >= f.half_length() - 1.2 && std::abs(ball.y()) >= f.half_width() / 2) return Zone::kCorner;
  if (std::abs(ball.y()) >= f.half_width() / 2) return Zone::kSide;
  return Zone::kCentral;
}

const char* behavior_name(Behavior b) {
  switch (b) {
    case Behavior::kReceive: return "receive";
    case Behavior::kRun: return "run";
    case Behavior::kDecoy: return "decoy";
    case Behavior::kScreen: return "screen";
    case Behavior::kSupport: return "support";
  }
  return "?";
}

Vec2 RolePoint::resolve(const Vec2& ball, const Field& f) const {
  double side = ball.y() >= 0 ? 1.0 : -1.0;
  switch (frame) {
    case Frame::kGoal: return {f.half_length() - p.x(), side * p.y()};
    case Frame::kArea: return {f.half_length() - f.penalty_area_depth - p.x(), side * p.y()};
    case Frame::kBall: return {ball.x() + p.x(), ball.y() + side * p.y()};
  }
  return p;
}

std::vector<Vec2> reference_balls(Zone zone, const Field& f) {
  double hl = f.half_length(), hw = f.half_width();
  switch (zone) {
    case Zone::kCorner: return {{hl - 0.2, hw - 0.2}, {hl - 1.0, hw - 0.2}};
    case Zone::kSide: return {{hl * 0.5, hw - 0.2}, {0.5, hw - 0.2}, {hl - 1.5, hw - 0.4}};
    case Zone::kCentral: return {{hl * 0.5, 0.3}, {0.8, 0.0}, {hl * 0.6, hw * 0.4}};
    case Zone::kOwnHalf: return {{-hl * 0.5, hw - 0.2}, {-1.0, 0.3}, {-hl * 0.6, hw * 0.4}};
  }
  return {};
}

Vec2 legal_target(Vec2 p, const Vec2& ball, const RuleSet& rules) {
  const Field& f = rules.field;
  const double m = 0.15;
  p.x() = std::clamp(p.x(), -f.half_length() + m, f.half_length() - m);
  p.y() = std::clamp(p.y(), -f.half_width() + m, f.half_width() - m);
  // Out of both defence areas (theirs with the rule margin), towards the field centre.
  for (int side : {+1, -1}) {
    double margin = side > 0 ? rules.defense_area_margin + 0.05 : f.max_robot_radius + 0.05;
    for (int it = 0; it < 100 && f.in_defense_area(p, side, margin); ++it) p.x() -= side * 0.05;
  }
  Vec2 d = p - ball;
  double keep = rules.defender_distance + 0.1;
  if (d.norm() < keep) p = ball + (d.norm() > 1e-9 ? Vec2(d.normalized()) : Vec2(-1, 0)) * keep;
  return p;
}

int RoutineBook::find(const std::string& name) const {
  for (std::size_t i = 0; i < routines.size(); ++i)
    if (routines[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

using nlohmann::json;

std::string fmt_point(const Vec2& p) {
  std::ostringstream o;
  o.precision(3);
  o << "(" << p.x() << ", " << p.y() << ")";
  return o.str();
}

struct Ctx {
  const std::string& source;
  std::string routine;
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw DataError(what, source + ": " + routine + (field.empty() ? "" : ": " + field));
  }
};

const json& need(const Ctx& c, const json& j, const char* key, const std::string& field) {
  if (!j.is_object() || !j.contains(key)) c.fail(field + key, "missing field");
  return j.at(key);
}

double number(const Ctx& c, const json& j, const std::string& field) {
  if (!j.is_number()) c.fail(field, "expected a number");
  double v = j.get<double>();
  if (!std::isfinite(v)) c.fail(field, "not a finite number");
  return v;
}

RolePoint parse_point(const Ctx& c, const json& j, const std::string& field) {
  if (!j.is_object()) c.fail(field, "expected an object {\"frame\": ..., \"x\": ..., \"y\": ...}");
  RolePoint rp;
  std::string fr = j.value("frame", "goal");
  if (fr == "goal") rp.frame = Frame::kGoal;
  else if (fr == "area") rp.frame = Frame::kArea;
  else if (fr == "ball") rp.frame = Frame::kBall;
  else c.fail(field + ".frame", "unknown frame '" + fr + "' (goal, area, ball)");
  rp.p = {number(c, need(c, j, "x", field + "."), field + ".x"), number(c, need(c, j, "y", field + "."), field + ".y")};
  return rp;
}

Behavior parse_behavior(const Ctx& c, const std::string& b, const std::string& field) {
  for (Behavior x : {Behavior::kReceive, Behavior::kRun, Behavior::kDecoy, Behavior::kScreen, Behavior::kSupport})
    if (b == behavior_name(x)) return x;
  c.fail(field, "unknown behavior '" + b + "' (receive, run, decoy, screen, support)");
}

Zone parse_zone(const Ctx& c, const std::string& z) {
  for (Zone x : {Zone::kCorner, Zone::kSide, Zone::kCentral, Zone::kOwnHalf})
    if (z == zone_name(x)) return x;
  c.fail("zone", "unknown zone '" + z + "' (corner, side, central, own-half)");
}

void validate(const Ctx& c, const Routine& r, const RuleSet& rules) {
  RuleChecker rc(rules);
  const Field& f = rules.field;
  int max_roles = rules.robots_per_team - 2;  // place kicker and goalie are not roles
  if (static_cast<int>(r.roles.size()) > max_roles)
    c.fail("roles", std::to_string(r.roles.size()) + " roles but only " + std::to_string(max_roles) +
                        " field players besides the kicker under rule set " + rules.name);
  bool any_receiver = false;
  for (const Role& role : r.roles) any_receiver |= role.receives();
  if (!any_receiver && !r.shoot) c.fail("roles", "no receiver and no direct shot: the kicker has no option");
  for (const Vec2& ball : reference_balls(r.zone, f)) {
    for (std::size_t i = 0; i < r.roles.size(); ++i) {
      const Role& role = r.roles[i];
      std::string base = "roles[" + std::to_string(i) + "] '" + role.name + "'";
      for (auto [pt, what] : {std::pair{&role.start, ".start"}, std::pair{&role.target, ".target"}}) {
        Vec2 p = pt->resolve(ball, f);
        Violation v = rc.attacker_point(p);
        if (!f.in_field(p, -0.1)) v = Violation::kOutOfField;
        if (v != Violation::kNone)
          c.fail(base + what, std::string(violation_name(v)) + ": point " + fmt_point(p) + " for the " +
                                  zone_name(r.zone) + " reference ball " + fmt_point(ball) + " (rule set " +
                                  rules.name + ")");
        // Keep clear of the kicker's run-up: no ball-relative point within 0.5 m of the ball.
        // (Goal/area points may meet the ball for some kick spots; legal_target moves them.)
        if (pt->frame == Frame::kBall && (p - ball).norm() < rules.defender_distance)
          c.fail(base + what, "keep-out: point " + fmt_point(p) + " is within " +
                                  std::to_string(rules.defender_distance) + " m of the reference ball " +
                                  fmt_point(ball));
      }
    }
  }
}

}  // namespace

RoutineBook RoutineBook::from_json(const json& j, const RuleSet& rules, const std::string& source) {
  Ctx top{source, ""};
  if (!j.is_object()) top.fail("", "expected an object with \"routines\"");
  if (j.value("version", 1) != 1) top.fail("version", "unsupported version");
  const json& arr = need(top, j, "routines", "");
  if (!arr.is_array()) top.fail("routines", "expected an array");
  RoutineBook book;
  std::set<std::string> names;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const json& jr = arr[i];
    Ctx c{source, "routine #" + std::to_string(i)};
    Routine r;
    const json& jn = need(c, jr, "name", "");
    if (!jn.is_string() || jn.get<std::string>().empty()) c.fail("name", "expected a non-empty string");
    r.name = jn.get<std::string>();
    c.routine = "routine '" + r.name + "' (#" + std::to_string(i) + ")";
    if (!names.insert(r.name).second) c.fail("name", "duplicate routine name");
    const json& jz = need(c, jr, "zone", "");
    if (!jz.is_string()) c.fail("zone", "expected a string");
    r.zone = parse_zone(c, jz.get<std::string>());
    r.description = jr.value("description", "");
    if (jr.contains("shoot")) {
      if (!jr["shoot"].is_boolean()) c.fail("shoot", "expected true or false");
      r.shoot = jr["shoot"].get<bool>();
    }
    const json& roles = need(c, jr, "roles", "");
    if (!roles.is_array()) c.fail("roles", "expected an array");
    std::set<std::string> role_names;
    for (std::size_t k = 0; k < roles.size(); ++k) {
      const json& jo = roles[k];
      std::string field = "roles[" + std::to_string(k) + "]";
      Role role;
      const json& nm = need(c, jo, "name", field + ".");
      if (!nm.is_string()) c.fail(field + ".name", "expected a string");
      role.name = nm.get<std::string>();
      if (!role_names.insert(role.name).second) c.fail(field + ".name", "duplicate role name '" + role.name + "'");
      const json& bh = need(c, jo, "behavior", field + ".");
      if (!bh.is_string()) c.fail(field + ".behavior", "expected a string");
      role.behavior = parse_behavior(c, bh.get<std::string>(), field + ".behavior");
      role.target = parse_point(c, need(c, jo, "target", field + "."), field + ".target");
      role.start = jo.contains("start") ? parse_point(c, jo["start"], field + ".start") : role.target;
      if (jo.contains("delay")) {
        role.delay = number(c, jo["delay"], field + ".delay");
        if (role.delay < 0 || role.delay > 5) c.fail(field + ".delay", "must be in [0, 5] s");
      }
      if (jo.contains("lob")) {
        if (!jo["lob"].is_boolean()) c.fail(field + ".lob", "expected true or false");
        role.lob = jo["lob"].get<bool>();
      }
      r.roles.push_back(role);
    }
    validate(c, r, rules);
    book.routines.push_back(std::move(r));
  }
  if (book.routines.empty()) top.fail("routines", "no routines");
  return book;
}

RoutineBook RoutineBook::load(const std::string& path, const RuleSet& rules) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open routines file", path);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw DataError(std::string("invalid JSON: ") + e.what(), path + ": byte " + std::to_string(e.byte));
  }
  return from_json(j, rules, path);
}

}  // namespace sslkit::plan
