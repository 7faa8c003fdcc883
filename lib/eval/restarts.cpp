#include "eval/restarts.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace sslkit::eval {

using nlohmann::json;

RestartDistribution RestartDistribution::default_mix(const RuleSet& rules) {
  RestartDistribution d;
  d.zones = {
      {"corner", 0.25, 0.80, 0.97, 0.70, 0.97},  // near the opponent's corner flag
      {"side", 0.30, 0.15, 0.80, 0.60, 0.97},    // along the touch line, attacking half
      {"central", 0.25, 0.20, 0.75, 0.00, 0.50}, // in front of the box, at distance
      {"own-half", 0.20, -0.80, 0.00, 0.00, 0.95},
  };
  // 2017: kicks closer than 0.7 m to the area were moved out to 0.7 m (PLANNING.md §3.1);
  // today's rules have no such rule but the 0.2 m attacker margin plus the 0.5 m
  // defender distance make kicks nearer than ~0.7 m unplayable as well.
  d.min_defense_area_distance = std::max(0.7, rules.free_kick_defense_area_distance);
  return d;
}

namespace {
[[noreturn]] void bad(const std::string& where, const std::string& what) { throw UsageError(what, where); }

double num(const json& j, const std::string& where, const std::string& path, double lo, double hi) {
  if (!j.is_number()) bad(where, "'" + path + "' must be a number");
  double v = j.get<double>();
  if (!(v >= lo && v <= hi))
    bad(where, "'" + path + "' must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

void range(const json& j, const std::string& where, const std::string& path, double lo, double hi,
           double& a, double& b) {
  if (!j.is_array() || j.size() != 2) bad(where, "'" + path + "' must be [low, high]");
  a = num(j[0], where, path + "[0]", lo, hi);
  b = num(j[1], where, path + "[1]", lo, hi);
  if (a > b) bad(where, "'" + path + "': low > high");
}
}  // namespace

RestartDistribution RestartDistribution::from_json(const json& j, const RuleSet& rules,
                                                   const std::string& where) {
  RestartDistribution d = default_mix(rules);
  if (!j.is_object()) bad(where, "a restart distribution must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "zones" && it.key() != "line_margin" && it.key() != "min_defense_area_distance")
      bad(where, "unknown key '" + it.key() + "'");
  if (j.contains("line_margin")) d.line_margin = num(j["line_margin"], where, "line_margin", 0, 1);
  if (j.contains("min_defense_area_distance"))
    d.min_defense_area_distance =
        num(j["min_defense_area_distance"], where, "min_defense_area_distance", 0, 3);
  if (j.contains("zones")) {
    const json& zs = j["zones"];
    if (!zs.is_array() || zs.empty() || zs.size() > 64) bad(where, "'zones' must be a list of 1..64 zones");
    d.zones.clear();
    double total = 0;
    for (std::size_t i = 0; i < zs.size(); ++i) {
      const json& z = zs[i];
      std::string p = "zones[" + std::to_string(i) + "]";
      if (!z.is_object()) bad(where, "'" + p + "' must be an object");
      RestartZone r;
      if (!z.contains("name") || !z["name"].is_string() || z["name"].get<std::string>().empty())
        bad(where, "'" + p + ".name' must be a non-empty string");
      r.name = z["name"].get<std::string>();
      r.weight = z.contains("weight") ? num(z["weight"], where, p + ".weight", 0, 1e6) : 1.0;
      if (!z.contains("u") || !z.contains("v")) bad(where, "'" + p + "' needs 'u' and 'v' ranges");
      range(z["u"], where, p + ".u", -1, 1, r.u_min, r.u_max);
      range(z["v"], where, p + ".v", 0, 1, r.v_min, r.v_max);
      total += r.weight;
      d.zones.push_back(r);
    }
    if (total <= 0) bad(where, "zone weights sum to zero");
  }
  return d;
}

RestartDistribution RestartDistribution::load(const std::string& path, const RuleSet& rules) {
  std::ifstream in(path);
  if (!in) throw UsageError(std::string("cannot open: ") + std::strerror(errno), path);
  std::stringstream ss;
  ss << in.rdbuf();
  json j = json::parse(ss.str(), nullptr, false);
  if (j.is_discarded()) throw UsageError("not valid JSON", path);
  return from_json(j, rules, path);
}

json RestartDistribution::to_json() const {
  json zs = json::array();
  for (const auto& z : zones)
    zs.push_back({{"name", z.name}, {"weight", z.weight}, {"u", {z.u_min, z.u_max}}, {"v", {z.v_min, z.v_max}}});
  return {{"zones", zs}, {"line_margin", line_margin}, {"min_defense_area_distance", min_defense_area_distance}};
}

RestartDistribution::Sample RestartDistribution::sample(const Field& f, Rng& rng) const {
  Sample s;
  double total = 0;
  for (const auto& z : zones) total += z.weight;
  double pick = rng.uniform() * total;
  for (s.zone = 0; s.zone + 1 < zones.size(); ++s.zone) {
    pick -= zones[s.zone].weight;
    if (pick < 0) break;
  }
  const RestartZone& z = zones[s.zone];
  const double hx = f.half_length() - line_margin, hy = f.half_width() - line_margin;
  auto clamp_in = [&](Vec2 p) {
    return Vec2(std::clamp(p.x(), -hx, hx), std::clamp(p.y(), -hy, hy));
  };
  for (int attempt = 0; attempt < 64; ++attempt) {
    double u = rng.uniform(z.u_min, z.u_max), v = rng.uniform(z.v_min, z.v_max);
    double sign = rng.chance(0.5) ? 1.0 : -1.0;
    Vec2 p = clamp_in({u * f.half_length(), sign * v * f.half_width()});
    if (f.distance_to_defense_area(p, +1) >= min_defense_area_distance) {
      s.pos = p;
      return s;
    }
  }
  // The zone lies (almost) inside the forbidden band: move the last draw back
  // along x until it is legal, as a referee would place the ball.
  double u = 0.5 * (z.u_min + z.u_max), v = 0.5 * (z.v_min + z.v_max);
  Vec2 p = clamp_in({u * f.half_length(), v * f.half_width()});
  while (f.distance_to_defense_area(p, +1) < min_defense_area_distance && p.x() > -hx) p.x() -= 0.05;
  s.pos = p;
  return s;
}

}  // namespace sslkit::eval
