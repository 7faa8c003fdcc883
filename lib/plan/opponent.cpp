#include "plan/opponent.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace sslkit::plan {

const char* action_type_name(ActionType t) {
  switch (t) {
    case ActionType::kAny: return "any";
    case ActionType::kPass: return "pass";
    case ActionType::kLob: return "lob";
    case ActionType::kShoot: return "shoot";
    case ActionType::kDribble: return "dribble";
    case ActionType::kWait: return "wait";
  }
  return "?";
}

std::string InitialAction::describe() const {
  if (!forced()) return "";
  std::string s = action_type_name(type);
  if (!role.empty()) s += "(" + role + ")";
  return s;
}

bool glob_match(const std::string& p, const std::string& s) {
  // Iterative wildcard match with backtracking to the last '*'.
  std::size_t i = 0, j = 0, star = std::string::npos, mark = 0;
  while (j < s.size()) {
    if (i < p.size() && p[i] == s[j]) ++i, ++j;
    else if (i < p.size() && p[i] == '*') star = i++, mark = j;
    else if (star != std::string::npos) i = star + 1, j = ++mark;
    else return false;
  }
  while (i < p.size() && p[i] == '*') ++i;
  return i == p.size();
}

namespace {
bool matches(const std::string& pat, const Routine& r) {
  if (pat.rfind("zone:", 0) == 0) return pat.substr(5) == zone_name(r.zone);
  return glob_match(pat, r.name);
}
}  // namespace

bool OpponentConfig::allowed(const Routine& r) const {
  for (const auto& d : deny)
    if (matches(d, r)) return false;
  if (allow.empty()) return true;
  for (const auto& a : allow)
    if (matches(a, r)) return true;
  return false;
}

const std::vector<std::string>* OpponentConfig::routines_for(Zone zone, const std::string& formation) const {
  if (auto z = formation_routines.find(zone); z != formation_routines.end())
    if (auto f = z->second.find(formation); f != z->second.end()) return &f->second;
  auto it = zone_routines.find(zone);
  return it == zone_routines.end() ? nullptr : &it->second;
}

bool OpponentConfig::allowed(const Routine& r, Zone zone, const std::string& formation) const {
  if (!allowed(r)) return false;
  const std::vector<std::string>* list = routines_for(zone, formation);
  if (!list) return true;
  for (const auto& a : *list)
    if (matches(a, r)) return true;
  return false;
}

namespace {
using nlohmann::json;
std::vector<std::string> strings(const json& j, const std::string& where) {
  if (!j.is_array()) throw DataError("expected an array of strings", where);
  std::vector<std::string> v;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_string()) throw DataError("expected a string", where + "[" + std::to_string(i) + "]");
    v.push_back(j[i].get<std::string>());
  }
  return v;
}
// A zone name of zone_routines / formation_routines.
Zone zone_key(const std::string& name, const std::string& where) {
  for (Zone x : {Zone::kCorner, Zone::kSide, Zone::kCentral, Zone::kOwnHalf})
    if (name == zone_name(x)) return x;
  throw DataError("unknown zone '" + name + "' (corner, side, central, own-half)", where);
}
// A routine list: an empty one would leave the zone without any routine (no legal free kick).
std::vector<std::string> patterns(const json& j, const std::string& where) {
  std::vector<std::string> v = strings(j, where);
  if (v.empty()) throw DataError("expected at least one routine pattern", where);
  return v;
}
double num(const json& j, const char* key, double dflt, const std::string& where) {
  if (!j.contains(key)) return dflt;
  if (!j[key].is_number()) throw DataError("expected a number", where + "." + key);
  return j[key].get<double>();
}
}  // namespace

OpponentConfig OpponentConfig::from_json(const json& j, const std::string& where) {
  OpponentConfig c;
  if (!j.is_object()) throw DataError("expected an object", where);
  for (auto it = j.begin(); it != j.end(); ++it) {
    static const char* keys[] = {"name",    "description", "initial_action", "allow", "deny", "zone_routines",
                                 "formation_routines", "defense", "model", "race", "rewards"};
    bool ok = false;
    for (const char* k : keys) ok |= it.key() == k;
    if (!ok) throw DataError("unknown field '" + it.key() + "'", where);
  }
  if (j.contains("name")) {
    if (!j["name"].is_string()) throw DataError("expected a string", where + ": name");
    c.name = j["name"].get<std::string>();
  }
  if (j.contains("initial_action") && !j["initial_action"].is_null()) {
    const json& a = j["initial_action"];
    std::string w = where + ": initial_action";
    if (!a.is_object() || !a.contains("type") || !a["type"].is_string())
      throw DataError("expected {\"type\": \"pass|lob|shoot|dribble|wait\", \"role\": ...}", w);
    std::string t = a["type"].get<std::string>();
    bool found = false;
    for (ActionType x : {ActionType::kAny, ActionType::kPass, ActionType::kLob, ActionType::kShoot,
                         ActionType::kDribble, ActionType::kWait})
      if (t == action_type_name(x)) c.initial.type = x, found = true;
    if (!found) throw DataError("unknown action type '" + t + "'", w + ".type");
    if (a.contains("role")) {
      if (!a["role"].is_string()) throw DataError("expected a string", w + ".role");
      c.initial.role = a["role"].get<std::string>();
    }
  }
  if (j.contains("allow")) c.allow = strings(j["allow"], where + ": allow");
  if (j.contains("deny")) c.deny = strings(j["deny"], where + ": deny");
  if (j.contains("zone_routines")) {
    const json& z = j["zone_routines"];
    std::string w = where + ": zone_routines";
    if (!z.is_object()) throw DataError("expected an object {\"ZONE\": [routine patterns]}", w);
    for (auto it = z.begin(); it != z.end(); ++it)
      c.zone_routines[zone_key(it.key(), w)] = patterns(it.value(), w + "." + it.key());
  }
  if (j.contains("formation_routines")) {
    const json& z = j["formation_routines"];
    std::string w = where + ": formation_routines";
    if (!z.is_object()) throw DataError("expected an object {\"ZONE\": {\"FORMATION\": [routine patterns]}}", w);
    for (auto it = z.begin(); it != z.end(); ++it) {
      auto& m = c.formation_routines[zone_key(it.key(), w)];
      const std::string wz = w + "." + it.key();
      if (!it.value().is_object()) throw DataError("expected an object {\"FORMATION\": [routine patterns]}", wz);
      for (auto f = it.value().begin(); f != it.value().end(); ++f) m[f.key()] = patterns(f.value(), wz + "." + f.key());
    }
  }
  if (j.contains("defense")) c.defense = DefenseSetup::from_json(j["defense"], where + ": defense");
  if (j.contains("model")) {
    const json& m = j["model"];
    std::string w = where + ": model";
    if (!m.is_object()) throw DataError("expected an object", w);
    c.model.acc = num(m, "acc", c.model.acc, w);
    c.model.brake = num(m, "brake", c.model.acc, w);
    c.model.vel = num(m, "vel", c.model.vel, w);
    c.model.reaction_delay = num(m, "delay", c.model.reaction_delay, w);
    if (c.model.acc <= 0 || c.model.brake <= 0 || c.model.vel <= 0 || c.model.reaction_delay < 0)
      throw DataError("acc, brake, vel must be > 0 and delay >= 0", w);
  }
  if (j.contains("race")) {
    const json& r = j["race"];
    std::string w = where + ": race";
    if (!r.is_object()) throw DataError("expected an object", w);
    for (auto it = r.begin(); it != r.end(); ++it)
      if (it.key() != "chase" && it.key() != "chasers" && it.key() != "hold_radius")
        throw DataError("unknown field '" + it.key() + "'", w);
    ChaseRule rule;
    if (r.contains("chase")) {
      if (!r["chase"].is_string()) throw DataError("expected a string", w + ".chase");
      rule.chasers = ChaseRule::chasers_of(r["chase"].get<std::string>());
      if (rule.chasers < 0)
        throw DataError("unknown chase '" + r["chase"].get<std::string>() + "' (ball, receiver, hold)", w + ".chase");
    }
    if (r.contains("chasers")) {
      if (r.contains("chase")) throw DataError("give chase or chasers, not both", w);
      if (!r["chasers"].is_number_integer() || r["chasers"].get<int>() < -1 || r["chasers"].get<int>() > kMaxRobots)
        throw DataError("expected an integer from -1 (all) to 11", w + ".chasers");
      rule.chasers = r["chasers"].get<int>();
    }
    rule.hold_radius = num(r, "hold_radius", rule.hold_radius, w);
    if (!(rule.hold_radius >= 0) || rule.hold_radius > 5) throw DataError("expected 0 to 5 m", w + ".hold_radius");
    c.race = rule;
  }
  if (j.contains("rewards")) {
    const json& r = j["rewards"];
    std::string w = where + ": rewards";
    if (!r.is_object()) throw DataError("expected an object", w);
    Rewards& x = c.rewards;
    x.step = num(r, "step", x.step, w);
    x.goal = num(r, "goal", x.goal, w);
    x.pass = num(r, "pass", x.pass, w);
    x.intercepted = num(r, "intercepted", x.intercepted, w);
    x.out = num(r, "out", x.out, w);
    x.loose = num(r, "loose", x.loose, w);
    x.saved = num(r, "saved", x.saved, w);
    x.timeout = num(r, "timeout", x.timeout, w);
    x.wait = num(r, "wait", x.wait, w);
  }
  return c;
}

OpponentConfig OpponentConfig::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open opponent file", path);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw DataError(std::string("invalid JSON: ") + e.what(), path + ": byte " + std::to_string(e.byte));
  }
  return from_json(j, path);
}

}  // namespace sslkit::plan
