#include "eval/report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"

namespace sslkit::eval {

using nlohmann::json;

// ---------------------------------------------------------------- model

void KickRecord::quantize() {
  auto q = [](double v) { return std::round(v * 1000.0) / 1000.0; };
  restart = {q(restart.x()), q(restart.y())};
  if (shot_origin) shot_origin = Vec2(q(shot_origin->x()), q(shot_origin->y()));
}

OutcomeCounts Cell::counts() const {
  OutcomeCounts c;
  for (const auto& k : kicks) c.add(k.outcome);
  return c;
}

const Cell* Report::find(const std::string& opponent, const std::string& policy) const {
  for (const auto& c : cells)
    if (c.opponent == opponent && c.policy == policy) return &c;
  return nullptr;
}

namespace {
std::vector<std::string> unique_in_order(const std::vector<Cell>& cells, bool opponent) {
  std::vector<std::string> out;
  for (const auto& c : cells) {
    const std::string& s = opponent ? c.opponent : c.policy;
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}
}  // namespace

std::vector<std::string> Report::opponents() const { return unique_in_order(cells, true); }
std::vector<std::string> Report::policies() const { return unique_in_order(cells, false); }

Shard Shard::parse(const std::string& text) {
  auto slash = text.find('/');
  auto bad = [&] {
    return UsageError("shard must be K/N with 1 <= K <= N <= 100000, got '" + text + "'", "--shard");
  };
  if (slash == std::string::npos) throw bad();
  auto num = [&](const std::string& s) -> std::uint32_t {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
      throw bad();
    return static_cast<std::uint32_t>(std::stoul(s));
  };
  Shard sh{num(text.substr(0, slash)), num(text.substr(slash + 1))};
  if (sh.count == 0 || sh.count > 100000 || sh.index == 0 || sh.index > sh.count) throw bad();
  return sh;
}

// ---------------------------------------------------------------- JSON

namespace {

// Positions are stored to the millimetre: plenty for a plot, and short text.
double mm_round(double v) { return std::round(v * 1000.0) / 1000.0; }

json interval_json(const Interval& i) {
  return json::array({std::round(i.lo * 1e6) / 1e6, std::round(i.hi * 1e6) / 1e6});
}

json cell_json(const Cell& c) {
  OutcomeCounts n = c.counts();
  json outcomes = json::object();
  for (Outcome o : kAllOutcomes) outcomes[std::string(outcome_name(o))] = n[o];
  json records = json::array();
  for (const auto& k : c.kicks) {
    json r = json::array({k.index, std::string(outcome_name(k.outcome)), k.zone,
                          mm_round(k.restart.x()), mm_round(k.restart.y())});
    if (k.shot_origin) {
      r.push_back(mm_round(k.shot_origin->x()));
      r.push_back(mm_round(k.shot_origin->y()));
    }
    records.push_back(std::move(r));
  }
  return json{{"opponent", c.opponent},
              {"policy", c.policy},
              {"kicks", n.total()},
              {"goals", n.goals()},
              {"rate", std::round(n.rate() * 1e6) / 1e6},
              {"ci95", interval_json(n.goal_interval())},
              {"outcomes", outcomes},
              {"records", records}};
}

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw DataError(what, where);
}

const json& field(const json& j, const char* key, const std::string& where,
                  const std::string& path) {
  if (!j.is_object() || !j.contains(key)) fail(where, "missing field '" + path + key + "'");
  return j.at(key);
}

double number(const json& v, const std::string& where, const std::string& path) {
  if (!v.is_number()) fail(where, "field '" + path + "' must be a number");
  double d = v.get<double>();
  if (!std::isfinite(d) || std::abs(d) > 1e6) fail(where, "field '" + path + "' out of range");
  return d;
}

std::uint64_t count(const json& v, const std::string& where, const std::string& path) {
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
    fail(where, "field '" + path + "' must be a non-negative integer");
  return v.get<std::uint64_t>();
}

std::string text(const json& v, const std::string& where, const std::string& path) {
  if (!v.is_string()) fail(where, "field '" + path + "' must be a string");
  return v.get<std::string>();
}

}  // namespace

json to_json(const Report& r) {
  json cells = json::array();
  for (const auto& c : r.cells) cells.push_back(cell_json(c));
  return json{{"sslkit_report", Report::kFormatVersion},
              {"config", r.config},
              {"coverage", {{"count", r.coverage.count}, {"present", r.coverage.present}}},
              {"results", cells}};
}

Report report_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) fail(where, "a report must be a JSON object");
  auto version = count(field(j, "sslkit_report", where, ""), where, "sslkit_report");
  if (version != Report::kFormatVersion)
    fail(where, "unsupported report format version " + std::to_string(version));
  Report r;
  r.config = field(j, "config", where, "");
  if (!r.config.is_object()) fail(where, "field 'config' must be an object");

  const json& cov = field(j, "coverage", where, "");
  r.coverage.count = static_cast<std::uint32_t>(
      std::min<std::uint64_t>(count(field(cov, "count", where, "coverage."), where, "coverage.count"),
                              100001));
  if (r.coverage.count == 0 || r.coverage.count > 100000) fail(where, "coverage.count out of range");
  const json& present = field(cov, "present", where, "coverage.");
  if (!present.is_array() || present.empty() || present.size() > r.coverage.count)
    fail(where, "coverage.present must be a non-empty list of shard numbers");
  r.coverage.present.clear();
  for (const auto& p : present) {
    auto k = count(p, where, "coverage.present[]");
    if (k == 0 || k > r.coverage.count) fail(where, "coverage.present: shard " + std::to_string(k) + " out of range");
    if (!r.coverage.present.empty() && k <= r.coverage.present.back())
      fail(where, "coverage.present must be strictly increasing");
    r.coverage.present.push_back(static_cast<std::uint32_t>(k));
  }

  const json& results = field(j, "results", where, "");
  if (!results.is_array()) fail(where, "field 'results' must be a list");
  std::set<std::pair<std::string, std::string>> seen;
  for (std::size_t ci = 0; ci < results.size(); ++ci) {
    const json& cj = results[ci];
    const std::string p = "results[" + std::to_string(ci) + "].";
    Cell c;
    c.opponent = text(field(cj, "opponent", where, p), where, p + "opponent");
    c.policy = text(field(cj, "policy", where, p), where, p + "policy");
    if (!seen.insert({c.opponent, c.policy}).second)
      fail(where, "results: " + c.policy + " vs " + c.opponent + " appears twice");
    const json& recs = field(cj, "records", where, p);
    if (!recs.is_array()) fail(where, "field '" + p + "records' must be a list");
    c.kicks.reserve(recs.size());
    for (std::size_t ki = 0; ki < recs.size(); ++ki) {
      const json& rj = recs[ki];
      const std::string rp = p + "records[" + std::to_string(ki) + "]";
      if (!rj.is_array() || (rj.size() != 5 && rj.size() != 7))
        fail(where, rp + " must be [index, outcome, zone, x, y] or with shot x, y");
      KickRecord k;
      auto idx = count(rj[0], where, rp + "[0]");
      if (idx > 0xffffffffu) fail(where, rp + ": kick index out of range");
      k.index = static_cast<std::uint32_t>(idx);
      if (!c.kicks.empty() && k.index <= c.kicks.back().index)
        fail(where, rp + ": kick indices must be strictly increasing");
      auto o = outcome_from_name(text(rj[1], where, rp + "[1]"));
      if (!o) fail(where, rp + ": unknown outcome '" + rj[1].get<std::string>() + "'");
      k.outcome = *o;
      k.zone = text(rj[2], where, rp + "[2]");
      k.restart = {number(rj[3], where, rp + "[3]"), number(rj[4], where, rp + "[4]")};
      if (rj.size() == 7)
        k.shot_origin = Vec2(number(rj[5], where, rp + "[5]"), number(rj[6], where, rp + "[6]"));
      c.kicks.push_back(std::move(k));
    }
    // The summary is derived; a mismatch means the file was edited or damaged.
    OutcomeCounts n = c.counts();
    if (count(field(cj, "kicks", where, p), where, p + "kicks") != n.total() ||
        count(field(cj, "goals", where, p), where, p + "goals") != n.goals())
      fail(where, p + "kicks/goals do not match the records");
    const json& oj = field(cj, "outcomes", where, p);
    for (Outcome o : kAllOutcomes) {
      std::string name(outcome_name(o));
      if (count(field(oj, name.c_str(), where, p + "outcomes."), where, p + "outcomes." + name) != n[o])
        fail(where, p + "outcomes." + name + " does not match the records");
    }
    r.cells.push_back(std::move(c));
  }
  return r;
}

std::string report_json_text(const Report& r) { return to_json(r).dump(1) + "\n"; }

Report read_report_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(std::string("cannot open: ") + std::strerror(errno), path);
  // Reports are text summaries; refuse absurd sizes instead of allocating them.
  in.seekg(0, std::ios::end);
  auto size = static_cast<std::streamoff>(in.tellg());
  if (size > (std::streamoff{1} << 30)) throw DataError("report larger than 1 GiB", path);
  in.seekg(0);
  std::string data(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)), '\0');
  in.read(data.data(), static_cast<std::streamsize>(data.size()));
  json j = json::parse(data, nullptr, false);
  if (j.is_discarded()) throw DataError("not valid JSON", path);
  return report_from_json(j, path);
}

// ---------------------------------------------------------------- merge

Report merge_reports(const std::vector<Report>& parts, const std::vector<std::string>& names) {
  if (parts.empty()) throw UsageError("nothing to merge");
  auto name = [&](std::size_t i) { return i < names.size() ? names[i] : "report " + std::to_string(i + 1); };
  Report out;
  out.config = parts[0].config;
  out.coverage.count = parts[0].coverage.count;
  out.coverage.present.clear();
  std::set<std::uint32_t> shards;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Report& p = parts[i];
    if (p.config != out.config)
      throw DataError("configuration differs from " + name(0) + "'s (seed, kicks, opponents, "
                      "policies, rules or restarts); only shards of one run can be merged",
                      name(i));
    if (p.coverage.count != out.coverage.count)
      throw DataError("shard count " + std::to_string(p.coverage.count) + " differs from " +
                          name(0) + "'s " + std::to_string(out.coverage.count),
                      name(i));
    for (auto k : p.coverage.present)
      if (!shards.insert(k).second)
        throw DataError("shard " + std::to_string(k) + "/" + std::to_string(p.coverage.count) +
                            " is present twice",
                        name(i));
  }
  out.coverage.present.assign(shards.begin(), shards.end());

  // Cells in the order of the first report, then any new ones in order of appearance.
  std::map<std::pair<std::string, std::string>, std::size_t> slot;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    for (const auto& c : parts[i].cells) {
      auto key = std::make_pair(c.opponent, c.policy);
      auto it = slot.find(key);
      if (it == slot.end()) {
        it = slot.emplace(key, out.cells.size()).first;
        out.cells.push_back(Cell{c.opponent, c.policy, {}});
      }
      auto& dst = out.cells[it->second].kicks;
      dst.insert(dst.end(), c.kicks.begin(), c.kicks.end());
    }
  }
  for (auto& c : out.cells) {
    std::sort(c.kicks.begin(), c.kicks.end(),
              [](const KickRecord& a, const KickRecord& b) { return a.index < b.index; });
    for (std::size_t k = 1; k < c.kicks.size(); ++k)
      if (c.kicks[k].index == c.kicks[k - 1].index)
        throw DataError("kick " + std::to_string(c.kicks[k].index) + " of " + c.policy + " vs " +
                        c.opponent + " is present twice");
  }
  if (out.coverage.complete()) out.coverage = Coverage{};
  return out;
}

// ---------------------------------------------------------------- text

namespace {

// Callers pass literal formats with one double conversion; the check cannot see through.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}
#pragma GCC diagnostic pop

std::string pct(double p) { return fmt("%.1f", p * 100.0); }

std::string pad(const std::string& s, std::size_t w, bool right = false) {
  if (s.size() >= w) return s;
  return right ? std::string(w - s.size(), ' ') + s : s + std::string(w - s.size(), ' ');
}

std::string coverage_note(const Report& r) {
  if (r.coverage.count == 1) return "";
  // Appended piece by piece: `" " + std::to_string(k)` trips GCC 12's -Wrestrict false positive.
  std::string s = "shards";
  for (auto k : r.coverage.present) {
    s += ' ';
    s += std::to_string(k);
  }
  s += " of ";
  s += std::to_string(r.coverage.count);
  return s;
}

std::string config_line(const Report& r) {
  std::string s;
  auto add = [&](const char* key, const char* label) {
    if (!r.config.contains(key)) return;
    const json& v = r.config[key];
    s += s.empty() ? "" : ", ";
    s += label;
    s += " ";
    s += v.is_string() ? v.get<std::string>() : v.dump();
  };
  add("seed", "seed");
  add("kicks", "kicks");
  add("mode", "mode");
  add("rules", "rules");
  return s;
}

}  // namespace

std::string format_table(const Report& r) {
  std::size_t ow = 8, pw = 6;
  for (const auto& c : r.cells) {
    ow = std::max(ow, c.opponent.size());
    pw = std::max(pw, c.policy.size());
  }
  std::ostringstream o;
  o << pad("opponent", ow) << "  " << pad("policy", pw) << "  kicks  goals   rate  95% CI        "
    << " saved  intercepted  out  timeout  violation\n";
  for (const auto& c : r.cells) {
    OutcomeCounts n = c.counts();
    Interval ci = n.goal_interval();
    o << pad(c.opponent, ow) << "  " << pad(c.policy, pw) << "  "
      << pad(std::to_string(n.total()), 5, true) << "  " << pad(std::to_string(n.goals()), 5, true)
      << "  " << pad(pct(n.rate()) + "%", 6, true) << "  ["
      << pad(pct(ci.lo), 4, true) << ", " << pad(pct(ci.hi), 5, true) << "]  "
      << pad(std::to_string(n[Outcome::kSaved]), 5, true) << "  "
      << pad(std::to_string(n[Outcome::kIntercepted]), 11, true) << "  "
      << pad(std::to_string(n[Outcome::kOut]), 3, true) << "  "
      << pad(std::to_string(n[Outcome::kTimeout]), 7, true) << "  "
      << pad(std::to_string(n[Outcome::kRuleViolation]), 9, true) << "\n";
  }
  std::string cl = config_line(r), cov = coverage_note(r);
  if (!cl.empty() || !cov.empty()) o << "(" << cl << (cov.empty() ? "" : "; " + cov) << ")\n";
  return o.str();
}

std::string format_markdown(const Report& r) {
  std::ostringstream o;
  o << "# Free-kick evaluation\n\n";
  std::string cl = config_line(r), cov = coverage_note(r);
  if (!cl.empty()) o << "Configuration: " << cl << ".";
  if (!cov.empty()) o << " Partial report: " << cov << ".";
  if (!cl.empty() || !cov.empty()) o << "\n\n";
  o << "| opponent | policy | kicks | goals | rate | 95 % CI (Wilson) | saved | intercepted | out | "
       "timeout | rule violation |\n";
  o << "|---|---|---:|---:|---:|---|---:|---:|---:|---:|---:|\n";
  for (const auto& c : r.cells) {
    OutcomeCounts n = c.counts();
    Interval ci = n.goal_interval();
    o << "| " << c.opponent << " | " << c.policy << " | " << n.total() << " | " << n.goals()
      << " | " << pct(n.rate()) << " % | [" << pct(ci.lo) << ", " << pct(ci.hi) << "] | "
      << n[Outcome::kSaved] << " | " << n[Outcome::kIntercepted] << " | " << n[Outcome::kOut]
      << " | " << n[Outcome::kTimeout] << " | " << n[Outcome::kRuleViolation] << " |\n";
  }
  // Pooled per policy, as SRC's Table 1 summary does.
  auto policies = r.policies();
  if (r.opponents().size() > 1) {
    o << "\nPooled over opponents:\n\n| policy | kicks | goals | rate | 95 % CI |\n|---|---:|---:|---:|---|\n";
    for (const auto& p : policies) {
      OutcomeCounts n;
      for (const auto& c : r.cells)
        if (c.policy == p) n += c.counts();
      Interval ci = n.goal_interval();
      o << "| " << p << " | " << n.total() << " | " << n.goals() << " | " << pct(n.rate())
        << " % | [" << pct(ci.lo) << ", " << pct(ci.hi) << "] |\n";
    }
  }
  o << "\nConfiguration (JSON):\n\n```json\n" << r.config.dump(1) << "\n```\n";
  return o.str();
}

// ---------------------------------------------------------------- SVG

namespace {

const char* kPolicyColours[] = {"#4e79a7", "#e15759", "#59a14f", "#f28e2b",
                                "#b07aa1", "#76b7b2", "#edc948", "#9c755f"};

std::string esc(const std::string& s) {
  std::string o;
  for (char ch : s) {
    switch (ch) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += ch;
    }
  }
  return o;
}

std::string n1(double v) { return fmt("%.1f", v); }

struct FieldDims {
  double length = 9.0, width = 6.0, goal_width = 1.0, goal_depth = 0.18, area_depth = 1.0,
         area_width = 2.0, boundary = 0.3;
  bool quarter_circles = false;
  double stretch = 0.0;
};

FieldDims field_dims(const json& config) {
  FieldDims d;
  if (config.contains("field") && config["field"].is_object()) {
    const json& f = config["field"];
    auto get = [&](const char* k, double& v) {
      if (f.contains(k) && f[k].is_number()) v = f[k].get<double>();
    };
    get("length", d.length);
    get("width", d.width);
    get("goal_width", d.goal_width);
    get("goal_depth", d.goal_depth);
    get("penalty_area_depth", d.area_depth);
    get("penalty_area_width", d.area_width);
    get("boundary_width", d.boundary);
    get("defense_stretch", d.stretch);
    if (f.contains("defense_shape") && f["defense_shape"] == "quarter_circles") d.quarter_circles = true;
  }
  return d;
}

const char* outcome_colour(Outcome o) {
  switch (o) {
    case Outcome::kGoal: return "#2ca02c";
    case Outcome::kSaved: return "#d62728";
    case Outcome::kIntercepted: return "#9467bd";
    case Outcome::kOut: return "#7f7f7f";
    case Outcome::kTimeout: return "#8c564b";
    case Outcome::kRuleViolation: return "#ff7f0e";
  }
  return "#000000";
}

}  // namespace

std::string format_svg(const Report& r) {
  const auto opponents = r.opponents();
  const auto policies = r.policies();
  const double W = 960;
  std::ostringstream o;

  // --- part 1: rates with intervals, grouped by opponent.
  const double chart_top = 50, chart_h = 300, chart_left = 70, chart_w = W - chart_left - 30;
  double ymax = 0.1;
  for (const auto& c : r.cells) ymax = std::max(ymax, c.counts().goal_interval().hi);
  ymax = std::min(1.0, std::ceil(ymax * 10.0 - 1e-9) / 10.0);
  auto ypix = [&](double p) { return chart_top + chart_h * (1.0 - p / ymax); };

  // --- part 2 layout: one field panel per policy, two per row.
  const FieldDims fd = field_dims(r.config);
  const double panel_w = (W - 3 * 20) / 2;
  const double total_len = fd.length + 2 * fd.boundary;
  const double total_wid = fd.width + 2 * fd.boundary;
  const double scale = panel_w / total_len;
  const double panel_h = total_wid * scale;
  const double fields_top = chart_top + chart_h + 90;
  const std::size_t rows = (policies.size() + 1) / 2;
  const double H = fields_top + static_cast<double>(rows) * (panel_h + 40) + 40;

  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << n1(W) << "\" height=\"" << n1(H)
    << "\" viewBox=\"0 0 " << n1(W) << " " << n1(H) << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  o << "<text x=\"" << n1(W / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">"
    << "Free-kick score rate per opponent (bars: rate; whiskers: Wilson 95 % interval)</text>\n";
  std::string cl = config_line(r);
  if (!cl.empty())
    o << "<text x=\"" << n1(W / 2) << "\" y=\"40\" text-anchor=\"middle\" fill=\"#555555\">"
      << esc(cl + (coverage_note(r).empty() ? "" : "; " + coverage_note(r))) << "</text>\n";

  // Axes and grid.
  for (int t = 0; t <= static_cast<int>(std::lround(ymax * 10)); ++t) {
    double p = t / 10.0;
    double y = ypix(p);
    o << "<line x1=\"" << n1(chart_left) << "\" y1=\"" << n1(y) << "\" x2=\"" << n1(chart_left + chart_w)
      << "\" y2=\"" << n1(y) << "\" stroke=\"#dddddd\"/>\n";
    o << "<text x=\"" << n1(chart_left - 6) << "\" y=\"" << n1(y + 4) << "\" text-anchor=\"end\">"
      << t * 10 << " %</text>\n";
  }
  o << "<line x1=\"" << n1(chart_left) << "\" y1=\"" << n1(chart_top) << "\" x2=\"" << n1(chart_left)
    << "\" y2=\"" << n1(chart_top + chart_h) << "\" stroke=\"#000000\"/>\n";
  const double group_w = opponents.empty() ? chart_w : chart_w / static_cast<double>(opponents.size());
  const double bar_w = std::min(40.0, group_w * 0.8 / static_cast<double>(std::max<std::size_t>(1, policies.size())));
  for (std::size_t oi = 0; oi < opponents.size(); ++oi) {
    double gx = chart_left + group_w * static_cast<double>(oi);
    double bars_left = gx + (group_w - bar_w * static_cast<double>(policies.size())) / 2;
    for (std::size_t pi = 0; pi < policies.size(); ++pi) {
      const Cell* c = r.find(opponents[oi], policies[pi]);
      if (!c) continue;
      OutcomeCounts n = c->counts();
      Interval ci = n.goal_interval();
      double x = bars_left + bar_w * static_cast<double>(pi);
      double y = ypix(n.rate());
      o << "<rect x=\"" << n1(x + 1) << "\" y=\"" << n1(y) << "\" width=\"" << n1(bar_w - 2)
        << "\" height=\"" << n1(chart_top + chart_h - y) << "\" fill=\"" << kPolicyColours[pi % 8]
        << "\"><title>" << esc(c->policy + " vs " + c->opponent) << ": " << n.goals() << "/"
        << n.total() << " = " << pct(n.rate()) << " % [" << pct(ci.lo) << ", " << pct(ci.hi)
        << "]</title></rect>\n";
      double cx = x + bar_w / 2;
      o << "<line x1=\"" << n1(cx) << "\" y1=\"" << n1(ypix(ci.lo)) << "\" x2=\"" << n1(cx) << "\" y2=\""
        << n1(ypix(ci.hi)) << "\" stroke=\"#000000\"/>\n";
      for (double p : {ci.lo, ci.hi})
        o << "<line x1=\"" << n1(cx - 5) << "\" y1=\"" << n1(ypix(p)) << "\" x2=\"" << n1(cx + 5)
          << "\" y2=\"" << n1(ypix(p)) << "\" stroke=\"#000000\"/>\n";
      o << "<text x=\"" << n1(cx) << "\" y=\"" << n1(ypix(ci.hi) - 4) << "\" text-anchor=\"middle\" font-size=\"10\">"
        << pct(n.rate()) << "</text>\n";
    }
    o << "<text x=\"" << n1(gx + group_w / 2) << "\" y=\"" << n1(chart_top + chart_h + 18)
      << "\" text-anchor=\"middle\">" << esc(opponents[oi]) << "</text>\n";
  }
  // Legend of policies.
  for (std::size_t pi = 0; pi < policies.size(); ++pi) {
    double lx = chart_left + 150.0 * static_cast<double>(pi);
    double ly = chart_top + chart_h + 40;
    o << "<rect x=\"" << n1(lx) << "\" y=\"" << n1(ly - 10) << "\" width=\"12\" height=\"12\" fill=\""
      << kPolicyColours[pi % 8] << "\"/>\n<text x=\"" << n1(lx + 18) << "\" y=\"" << n1(ly) << "\">"
      << esc(policies[pi]) << "</text>\n";
  }

  // --- part 2: shot origins per policy (all opponents), coloured by outcome.
  o << "<text x=\"" << n1(W / 2) << "\" y=\"" << n1(fields_top - 22) << "\" text-anchor=\"middle\" font-size=\"16\">"
    << "Shot origins (attacking towards the right goal)</text>\n";
  double lx = 20;
  for (Outcome oc : kAllOutcomes) {
    o << "<circle cx=\"" << n1(lx + 5) << "\" cy=\"" << n1(fields_top - 8) << "\" r=\"4\" fill=\""
      << outcome_colour(oc) << "\"/><text x=\"" << n1(lx + 14) << "\" y=\"" << n1(fields_top - 4)
      << "\">" << outcome_name(oc) << "</text>\n";
    lx += 110;
  }
  for (std::size_t pi = 0; pi < policies.size(); ++pi) {
    double px = 20 + static_cast<double>(pi % 2) * (panel_w + 20);
    double py = fields_top + 20 + static_cast<double>(pi / 2) * (panel_h + 40);
    auto fx = [&](double x) { return px + (x + total_len / 2) * scale; };
    auto fy = [&](double y) { return py + (total_wid / 2 - y) * scale; };
    o << "<text x=\"" << n1(px) << "\" y=\"" << n1(py - 6) << "\">" << esc(policies[pi]) << "</text>\n";
    o << "<rect x=\"" << n1(px) << "\" y=\"" << n1(py) << "\" width=\"" << n1(panel_w) << "\" height=\""
      << n1(panel_h) << "\" fill=\"#3a7d44\"/>\n";
    o << "<g fill=\"none\" stroke=\"#ffffff\">\n";
    o << "<rect x=\"" << n1(fx(-fd.length / 2)) << "\" y=\"" << n1(fy(fd.width / 2)) << "\" width=\""
      << n1(fd.length * scale) << "\" height=\"" << n1(fd.width * scale) << "\"/>\n";
    o << "<line x1=\"" << n1(fx(0)) << "\" y1=\"" << n1(fy(fd.width / 2)) << "\" x2=\"" << n1(fx(0))
      << "\" y2=\"" << n1(fy(-fd.width / 2)) << "\"/>\n";
    for (int side : {-1, 1}) {
      double gl = side * fd.length / 2;
      if (fd.quarter_circles) {
        // 2017 defence area: quarter circles of radius depth joined by the stretch.
        double rr = fd.area_depth * scale, hs = fd.stretch / 2;
        double x0 = fx(gl), xin = fx(gl - side * fd.area_depth);
        int sweep = side > 0 ? 0 : 1;
        o << "<path d=\"M " << n1(x0) << " " << n1(fy(hs + fd.area_depth)) << " A " << n1(rr) << " "
          << n1(rr) << " 0 0 " << sweep << " " << n1(xin) << " " << n1(fy(hs)) << " L " << n1(xin) << " "
          << n1(fy(-hs)) << " A " << n1(rr) << " " << n1(rr) << " 0 0 " << sweep << " " << n1(x0) << " "
          << n1(fy(-hs - fd.area_depth)) << "\"/>\n";
      } else {
        double x0 = std::min(fx(gl), fx(gl - side * fd.area_depth));
        o << "<rect x=\"" << n1(x0) << "\" y=\"" << n1(fy(fd.area_width / 2)) << "\" width=\""
          << n1(fd.area_depth * scale) << "\" height=\"" << n1(fd.area_width * scale) << "\"/>\n";
      }
      double gx0 = std::min(fx(gl), fx(gl + side * fd.goal_depth));
      o << "<rect x=\"" << n1(gx0) << "\" y=\"" << n1(fy(fd.goal_width / 2)) << "\" width=\""
        << n1(fd.goal_depth * scale) << "\" height=\"" << n1(fd.goal_width * scale)
        << "\" stroke=\"#000000\"/>\n";
    }
    o << "</g>\n";
    std::size_t shots = 0;
    for (const auto& c : r.cells) {
      if (c.policy != policies[pi]) continue;
      for (const auto& k : c.kicks) {
        if (!k.shot_origin) continue;
        ++shots;
        o << "<circle cx=\"" << n1(fx(k.shot_origin->x())) << "\" cy=\"" << n1(fy(k.shot_origin->y()))
          << "\" r=\"2.5\" fill=\"" << outcome_colour(k.outcome) << "\" fill-opacity=\"0.7\"/>\n";
      }
    }
    o << "<text x=\"" << n1(px + panel_w) << "\" y=\"" << n1(py - 6) << "\" text-anchor=\"end\" fill=\"#555555\">"
      << shots << " shots</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

// ---------------------------------------------------------------- thresholds

MinRate MinRate::parse(const std::string& spec) {
  MinRate m;
  std::string value = spec;
  auto eq = spec.rfind('=');
  if (eq != std::string::npos) {
    std::string who = spec.substr(0, eq);
    value = spec.substr(eq + 1);
    auto at = who.find('@');
    m.policy = who.substr(0, at);
    if (at != std::string::npos) m.opponent = who.substr(at + 1);
    if (m.policy.empty() && at == std::string::npos)
      throw UsageError("empty policy name in '" + spec + "'", "--min-rate");
  }
  bool percent = !value.empty() && value.back() == '%';
  if (percent) value.pop_back();
  char* end = nullptr;
  double v = std::strtod(value.c_str(), &end);
  if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(v))
    throw UsageError("'" + spec + "' is not [POLICY[@OPPONENT]=]RATE (RATE like 0.2 or 20%)", "--min-rate");
  if (percent) v /= 100.0;
  if (v < 0 || v > 1) throw UsageError("rate must lie in [0, 1] (or 0%..100%): '" + spec + "'", "--min-rate");
  m.rate = v;
  return m;
}

std::vector<std::string> check_min_rates(const Report& r, const std::vector<MinRate>& limits) {
  std::vector<std::string> fails;
  for (const auto& lim : limits) {
    bool matched = false;
    for (const auto& c : r.cells) {
      if (!lim.policy.empty() && c.policy != lim.policy) continue;
      if (!lim.opponent.empty() && c.opponent != lim.opponent) continue;
      matched = true;
      double rate = c.counts().rate();
      if (rate < lim.rate)
        fails.push_back(c.policy + " vs " + c.opponent + ": " + pct(rate) + " % < " + pct(lim.rate) + " %");
    }
    if (!matched)
      fails.push_back("no result matches --min-rate " + (lim.policy.empty() ? std::string("*") : lim.policy) +
                      (lim.opponent.empty() ? "" : "@" + lim.opponent));
  }
  return fails;
}

// ---------------------------------------------------------------- files

void write_text_atomic(const std::string& path, const std::string& text) {
  std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(std::string("cannot write: ") + std::strerror(errno), tmp);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw Error("write failed", tmp);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    int e = errno;
    std::remove(tmp.c_str());
    throw Error(std::string("cannot rename into place: ") + std::strerror(e), path);
  }
}

}  // namespace sslkit::eval
