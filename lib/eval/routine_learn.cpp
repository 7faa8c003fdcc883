#include "eval/routine_learn.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "eval/kick_sim.hpp"
#include "eval/learn_common.hpp"
#include "eval/report.hpp"
#include "plan/formation.hpp"

namespace sslkit::eval {

namespace {

using nlohmann::json;
using learn::pct;
using learn::pval;
using learn::rate_text;
using learn::signed_points;

// Written at the start of every learned file's description: marks files this learner may
// replace or remove.
constexpr const char* kMark = "Learned by ssl-evaluate learn-routines";
constexpr const char* kGenericName = "default";  // the generic table's opponent name (and file)
constexpr plan::Zone kZones[] = {plan::Zone::kCorner, plan::Zone::kSide, plan::Zone::kCentral, plan::Zone::kOwnHalf};

std::string default_book_path() { return std::string(SSLKIT_DATA_DIR) + "/routines/routines.json"; }

OutcomeCounts counts_where(const Cell& c, const std::vector<plan::Zone>& zone_of, plan::Zone z) {
  OutcomeCounts n;
  for (std::size_t i = 0; i < c.kicks.size(); ++i)
    if (zone_of[i] == z) n.add(c.kicks[i].outcome);
  return n;
}

Policy fixed(const std::string& routine) {
  Policy p;
  p.kind = Policy::Kind::kFixed;
  p.routine = routine;
  return p;
}

// {"corner": ["routine"], ...}: the zone_routines of an opponent file. J: json for batch
// configurations and results, ordered_json for the file (zones in Zone order).
template <class J = json>
J zone_table_json(const RoutineLearnOpponent& o) {
  J z = J::object();
  for (const auto& zr : o.zones) z[plan::zone_name(zr.zone)] = zr.routines;
  return z;
}

// {"corner": {"b3-m0-w2": ["routine"]}, ...}: the formation_routines of an opponent file.
template <class J = json>
J formation_table_json(const RoutineLearnOpponent& o) {
  J z = J::object();
  for (const auto& f : o.formations) z[plan::zone_name(f.zone)][f.formation] = J::array({f.routine});
  return z;
}

// Per zone and defence set-up the candidate with the best shrunken rate; kept where it is not the
// zone's own choice. `formation_of[i]`: kick i's set-up (the same order as the pooled cells).
std::vector<FormationRoutine> choose_formation_routines(const RoutineLearnOpponent& g, const std::vector<std::string>& candidates,
                                                        const std::vector<const Cell*>& cells,
                                                        const std::vector<plan::Zone>& zone_of,
                                                        const std::vector<std::string>& formation_of,
                                                        const std::vector<std::map<plan::Zone, double>>& pooled,
                                                        double prior_kicks) {
  std::map<std::pair<plan::Zone, std::string>, std::vector<std::size_t>> kicks;
  for (std::size_t i = 0; i < zone_of.size(); ++i) kicks[{zone_of[i], formation_of[i]}].push_back(i);
  std::vector<FormationRoutine> out;
  for (const auto& [cell, idx] : kicks) {
    FormationRoutine f;
    f.zone = cell.first;
    f.formation = cell.second;
    f.kicks = idx.size();
    double best = -1;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      OutcomeCounts n;
      for (std::size_t i : idx) n.add(cells[k]->kicks[i].outcome);
      auto it = pooled[k].find(f.zone);
      const double prior = it == pooled[k].end() ? 0.0 : it->second;
      const double score = (static_cast<double>(n.goals()) + prior_kicks * prior) / (static_cast<double>(f.kicks) + prior_kicks);
      if (score > best) best = score, f.routine = candidates[k], f.counts = n, f.score = score;
    }
    std::string zone_choice;
    for (const auto& zr : g.zones)
      if (zr.zone == f.zone) zone_choice = zr.routines.front();
    if (f.routine != zone_choice) out.push_back(std::move(f));
  }
  return out;
}

// The generic table: the screen's cells of all opponents end to end (one cell per candidate),
// chosen with no prior, i.e. by the rates pooled over the opponents.
RoutineLearnOpponent pool_opponents(const RoutineLearnResult& res, const Report& screen, const BatchConfig& base,
                                    const std::vector<std::vector<plan::Zone>>& zones_of,
                                    const std::vector<std::map<plan::Zone, double>>& pooled, unsigned top,
                                    bool formations, double prior_kicks) {
  RoutineLearnOpponent g;
  g.opponent = kGenericName;
  Cell planner;
  std::vector<Cell> cells(res.candidates.size());
  std::vector<plan::Zone> zone_of;
  for (std::size_t oi = 0; oi < base.opponents.size(); ++oi) {
    const auto& name = base.opponents[oi].name;
    const Cell* pc = screen.find(name, "planner");
    planner.kicks.insert(planner.kicks.end(), pc->kicks.begin(), pc->kicks.end());
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const Cell* c = screen.find(name, "fixed:" + res.candidates[k]);
      cells[k].kicks.insert(cells[k].kicks.end(), c->kicks.begin(), c->kicks.end());
    }
    zone_of.insert(zone_of.end(), zones_of[oi].begin(), zones_of[oi].end());
  }
  std::vector<const Cell*> ptrs;
  for (auto& c : cells) {
    g.routines.push_back(c.counts());
    ptrs.push_back(&c);
  }
  g.planner = planner.counts();
  std::size_t best = 0;
  for (std::size_t k = 1; k < cells.size(); ++k)
    if (g.routines[k].goals() > g.routines[best].goals()) best = k;
  g.best_fixed = res.candidates[best];
  g.zones = choose_zone_routines(res.candidates, ptrs, planner, zone_of, pooled, 0.0, top);
  for (const auto& zr : g.zones) g.table_screen += zr.counts.front();
  if (formations) {
    // Each kick's scene at the command (the same for every policy: set up before anyone moves).
    std::vector<std::string> formation_of;
    for (std::size_t oi = 0; oi < base.opponents.size(); ++oi)
      for (const auto& k : screen.find(base.opponents[oi].name, "planner")->kicks) {
        const KickSetup setup = kick_setup(base, static_cast<std::uint32_t>(oi), 0, k.index);
        formation_of.push_back(plan::observe_formation(kick_scene(base, setup), base.rules.field).key());
      }
    g.formations = choose_formation_routines(g, res.candidates, ptrs, zone_of, formation_of, pooled, prior_kicks);
  }
  return g;
}

}  // namespace

std::uint64_t routine_confirm_seed(std::uint64_t training_seed) {
  return Rng::derive(training_seed, name_key("learn-routines confirmation")).next();
}

std::vector<ZoneRoutines> choose_zone_routines(const std::vector<std::string>& candidates,
                                               const std::vector<const Cell*>& cells, const Cell& planner,
                                               const std::vector<plan::Zone>& zone_of,
                                               const std::vector<std::map<plan::Zone, double>>& pooled,
                                               double prior_kicks, unsigned top) {
  if (cells.size() != candidates.size() || pooled.size() != candidates.size())
    throw Error("internal: one cell and one pooled rate per candidate expected");
  if (zone_of.size() != planner.kicks.size()) throw Error("internal: one zone per kick expected");
  for (const Cell* c : cells)
    if (c->kicks.size() != zone_of.size()) throw Error("internal: unpaired cell " + c->policy);
  std::vector<ZoneRoutines> out;
  for (plan::Zone z : kZones) {
    ZoneRoutines zr;
    zr.zone = z;
    zr.kicks = static_cast<std::uint64_t>(std::count(zone_of.begin(), zone_of.end(), z));
    if (zr.kicks == 0) continue;  // no evidence: the planner keeps its own choice there
    zr.planner = counts_where(planner, zone_of, z);
    std::vector<OutcomeCounts> in(cells.size());
    std::vector<double> score(cells.size()), prior(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
      in[k] = counts_where(*cells[k], zone_of, z);
      auto it = pooled[k].find(z);
      prior[k] = it == pooled[k].end() ? 0.0 : it->second;
      score[k] = (static_cast<double>(in[k].goals()) + prior_kicks * prior[k]) /
                 (static_cast<double>(zr.kicks) + prior_kicks);
    }
    std::vector<std::size_t> order(cells.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (score[a] != score[b]) return score[a] > score[b];
      return prior[a] > prior[b];
    });
    for (std::size_t i = 0; i < std::min<std::size_t>(top, order.size()); ++i) {
      zr.routines.push_back(candidates[order[i]]);
      zr.counts.push_back(in[order[i]]);
      zr.scores.push_back(score[order[i]]);
    }
    out.push_back(std::move(zr));
  }
  return out;
}

RoutineLearnResult learn_zone_routines(const RoutineLearnOptions& o, const SimulatorMaker& make_in) {
  if (!(o.alpha > 0 && o.alpha < 1)) throw UsageError("--alpha must be in (0, 1)", "--alpha");
  if (!(o.min_gain >= 0 && o.min_gain < 1)) throw UsageError("--min-gain must be in [0, 1)", "--min-gain");
  if (!(o.prior_kicks >= 0 && o.prior_kicks <= 1e6)) throw UsageError("--prior-kicks must be in [0, 1e6]", "--prior-kicks");
  if (o.top < 1) throw UsageError("--top must be at least 1", "--top");
  if (o.formations && !o.generic) throw UsageError("--formations needs --generic", "--formations");
  BatchOptions bo = o.batch;
  bo.policies = "planner";
  bo.initial_actions.clear();
  bo.shard.clear();
  BatchConfig base = make_batch_config(bo);

  const std::string book_path = bo.routines.empty() ? default_book_path() : bo.routines;
  const plan::RoutineBook book = plan::RoutineBook::load(book_path, base.rules);
  RoutineLearnResult res;
  if (o.candidates.empty()) {
    for (const auto& r : book.routines) res.candidates.push_back(r.name);
  } else {
    std::set<std::string> seen;
    for (const auto& c : o.candidates) {
      if (book.find(c) < 0) throw UsageError("no routine '" + c + "' in the routine book", "--candidates");
      if (!seen.insert(c).second) throw UsageError("routine '" + c + "' given twice", "--candidates");
      res.candidates.push_back(c);
    }
  }
  if (res.candidates.empty()) throw UsageError("no candidate routines", "--candidates");

  SimulatorMaker make = make_in;
  if (!make) make = [bo](const BatchConfig& c) { return make_kick_simulator(c, make_kick_settings(bo, c)); };
  std::atomic<std::uint64_t> played{0};
  RunOptions ro;
  ro.threads = bo.threads;
  ro.progress = false;  // one bar over the whole screen (below)

  // Screen: the planner and every candidate on the same kicks (one batch: the runner pairs them).
  BatchConfig sc = base;
  for (const auto& c : res.candidates) sc.policies.push_back(fixed(c));
  Report& screen = res.screen;
  if (!o.screen_report.empty()) {
    screen = read_report_file(o.screen_report);
    if (screen.config != sc.to_json())
      throw DataError("the screen was played with another configuration than this run's (seed, kicks, opponents, "
                      "candidates, rules, restarts or mode differ)",
                      o.screen_report + ": config");
    if (!screen.coverage.complete()) throw DataError("the screen is one shard only; merge it first", o.screen_report);
  } else {
    learn::ProgressMonitor monitor(bo.progress, std::uint64_t{sc.kicks} * sc.opponents.size() * sc.policies.size(),
                                   &played, "learn-routines screen");
    screen = run_batch(sc, learn::counted(make(sc), &played), ro);
  }

  const std::uint32_t confirm_kicks = o.confirm_kicks.value_or(base.kicks);
  res.config = base.to_json();
  res.config["learner"] = {{"candidates", res.candidates},
                           {"prior_kicks", o.prior_kicks},
                           {"top", o.top},
                           {"generic", o.generic},
                           {"formations", o.formations},
                           {"alpha", o.alpha},
                           {"min_gain", o.min_gain},
                           {"confirm_kicks", confirm_kicks},
                           {"confirm_seed", routine_confirm_seed(base.seed)}};
  // Each opponent's kick zones, and every candidate's rate per zone pooled over the opponents.
  std::vector<std::vector<plan::Zone>> zones_of(base.opponents.size());
  std::vector<std::map<plan::Zone, std::pair<std::uint64_t, std::uint64_t>>> pooled_n(res.candidates.size());
  for (std::size_t oi = 0; oi < base.opponents.size(); ++oi) {
    const Cell* pc = screen.find(base.opponents[oi].name, "planner");
    if (!pc) throw Error("internal: no planner cell for " + base.opponents[oi].name);
    for (const auto& k : pc->kicks) zones_of[oi].push_back(plan::classify_zone(k.restart, base.rules.field));
    for (std::size_t c = 0; c < res.candidates.size(); ++c) {
      const Cell* cc = screen.find(base.opponents[oi].name, "fixed:" + res.candidates[c]);
      if (!cc || cc->kicks.size() != zones_of[oi].size())
        throw Error("internal: no cell fixed:" + res.candidates[c] + " for " + base.opponents[oi].name);
      for (std::size_t i = 0; i < cc->kicks.size(); ++i) {
        auto& n = pooled_n[c][zones_of[oi][i]];
        n.first += cc->kicks[i].outcome == Outcome::kGoal;
        ++n.second;
      }
    }
  }
  std::vector<std::map<plan::Zone, double>> pooled(res.candidates.size());
  for (std::size_t c = 0; c < res.candidates.size(); ++c)
    for (const auto& [z, n] : pooled_n[c]) pooled[c][z] = static_cast<double>(n.first) / static_cast<double>(n.second);

  for (std::size_t oi = 0; oi < base.opponents.size(); ++oi) {
    const auto& opp = base.opponents[oi];
    RoutineLearnOpponent r;
    r.opponent = opp.name;
    const Cell* pc = screen.find(opp.name, "planner");
    r.planner = pc->counts();
    std::vector<const Cell*> cells;
    for (const auto& c : res.candidates) {
      cells.push_back(screen.find(opp.name, "fixed:" + c));
      r.routines.push_back(cells.back()->counts());
    }
    std::size_t best = 0;
    for (std::size_t k = 1; k < cells.size(); ++k)
      if (r.routines[k].goals() > r.routines[best].goals()) best = k;
    r.best_fixed = res.candidates[best];
    r.zones = choose_zone_routines(res.candidates, cells, *pc, zones_of[oi], pooled, o.prior_kicks, o.top);
    for (const auto& zr : r.zones) r.table_screen += zr.counts.front();
    res.opponents.push_back(std::move(r));
  }

  if (o.generic)
    res.opponents = {pool_opponents(res, screen, base, zones_of, pooled, o.top, o.formations, o.prior_kicks)};

  if (confirm_kicks > 0) {
    BatchConfig cc = base;
    cc.seed = routine_confirm_seed(base.seed);
    cc.kicks = confirm_kicks;
    Policy pi;
    pi.kind = Policy::Kind::kPlannerInitial;
    cc.policies.push_back(pi);
    std::set<std::string> fixed_names;
    json zr = json::object();
    for (const auto& r : res.opponents) {
      fixed_names.insert(r.best_fixed);
      zr[r.opponent] = zone_table_json(r);
    }
    if (o.generic) {
      const json table = zr[kGenericName];
      zr = json::object();
      const RoutineLearnOpponent& g = res.opponents.front();
      json fr = json::object();
      for (const auto& opp : base.opponents) {
        zr[opp.name] = table;
        if (!g.formations.empty()) fr[opp.name] = formation_table_json(g);
      }
      if (!fr.empty()) cc.extra["formation_routines"] = fr;
    }
    for (const auto& n : fixed_names) cc.policies.push_back(fixed(n));
    cc.extra["initial_actions"] = json::object();
    cc.extra["zone_routines"] = zr;
    played = 0;
    Report rep;
    {
      learn::ProgressMonitor monitor(bo.progress, std::uint64_t{confirm_kicks} * cc.opponents.size() * cc.policies.size(),
                                     &played, "confirm");
      rep = run_batch(cc, learn::counted(make(cc), &played), ro);
    }
    for (auto& r : res.opponents) {
      // The generic table's evidence: every opponent's kicks together.
      std::vector<std::string> played_against = {r.opponent};
      if (o.generic) {
        played_against.clear();
        for (const auto& opp : base.opponents) played_against.push_back(opp.name);
      }
      r.confirmed = true;
      for (const auto& name : played_against) {
        const Cell* c0 = rep.find(name, "planner");
        const Cell* c1 = rep.find(name, "planner+initial");
        const Cell* cf = rep.find(name, "fixed:" + r.best_fixed);
        if (!c0 || !c1 || !cf) throw Error("internal: missing confirmation cell for " + name);
        r.confirm_planner += c0->counts();
        r.confirm_table += c1->counts();
        r.confirm_fixed += cf->counts();
        learn::Paired p = learn::paired(*c0, *c1), pf = learn::paired(*cf, *c1);
        r.wins += p.wins, r.losses += p.losses;
        r.wins_fixed += pf.wins, r.losses_fixed += pf.losses;
      }
      r.p = mcnemar_one_sided(r.wins, r.losses);
    }
  }

  for (auto& r : res.opponents) {
    if (!r.confirmed) {
      r.reason = "not confirmed (--confirm-kicks 0): the screen's winners are optimistic, nothing written";
      continue;
    }
    const double gain = r.confirm_table.rate() - r.confirm_planner.rate();
    const double gain_fixed = r.confirm_table.rate() - r.confirm_fixed.rate();
    const std::string what = "table " + signed_points(gain) + " points over the planner (p = " + pval(r.p) + "), " +
                             signed_points(gain_fixed) + " over fixed:" + r.best_fixed + " on " +
                             std::to_string(r.confirm_table.total()) + " fresh kicks";
    if (gain <= 0)
      r.reason = what + ": not better than the planner";
    else if (gain < o.min_gain)
      r.reason = what + ": gain below --min-gain " + pct(o.min_gain) + " points";
    else if (!(r.p < o.alpha))
      r.reason = what + ": not significant at alpha " + pval(o.alpha);
    else
      r.chosen = true, r.reason = what;
  }
  return res;
}

std::string routine_file_text(const RoutineLearnResult& r, const RoutineLearnOpponent& o) {
  if (!o.chosen) throw Error("internal: no chosen table for " + o.opponent);
  const bool generic = r.config["learner"].value("generic", false);
  std::string models, prior;
  if (generic) {
    // Which defences the table was learned on, by name and content hash.
    for (const auto& e : r.config.value("opponents", json::array()))
      models += (models.empty() ? "" : ", ") + e.value("name", "") + " " + e.value("hash", "");
    models = "one table for the opponent models " + models;
    prior = "rates pooled over the opponents";
    if (r.config["learner"].value("formations", false))
      prior += "; per defence set-up (formation_routines) shrunk toward them by " +
               std::to_string(static_cast<int>(r.config["learner"].value("prior_kicks", 0.0))) + " kicks";
  } else {
    models = "model hash " + learn::model_hash(r.config, o.opponent);
    prior = "prior " + std::to_string(static_cast<int>(r.config["learner"].value("prior_kicks", 0.0))) + " kicks";
  }
  std::string desc = std::string(kMark) + " (seed " + std::to_string(r.config.value("seed", 0ull)) + ", " +
                     r.config.value("mode", std::string("?")) + " mode, rules " +
                     r.config.value("rules", std::string("?")) + ", " + models + "). Screen: " +
                     std::to_string(r.candidates.size()) + " routines x " + std::to_string(o.planner.total()) +
                     " kicks, " + prior + "; best single routine " + o.best_fixed + ". Confirmation (seed " +
                     std::to_string(r.config["learner"].value("confirm_seed", 0ull)) + "): table " +
                     rate_text(o.confirm_table) + " vs planner " + rate_text(o.confirm_planner) + " (" +
                     std::to_string(o.wins) + " won / " + std::to_string(o.losses) +
                     " lost, exact one-sided McNemar p = " + pval(o.p) + ") vs fixed:" + o.best_fixed + " " +
                     rate_text(o.confirm_fixed) + ".";
  std::string text =
      learn::opponent_file_text(o.opponent, desc, "zone_routines", zone_table_json<nlohmann::ordered_json>(o));
  if (o.formations.empty()) return text;
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  j["formation_routines"] = formation_table_json<nlohmann::ordered_json>(o);
  return j.dump(2) + "\n";
}

void write_routine_files(RoutineLearnResult& r, const std::string& dir) {
  learn::write_files(r, dir, routine_file_text, kMark, "learn-routines");
}

std::string format_routine_table(const RoutineLearnResult& r) {
  std::string out;
  char line[320];
  for (const auto& o : r.opponents) {
    out += o.opponent + ": planner " + rate_text(o.planner) + ", best single routine " + o.best_fixed + " ";
    for (std::size_t k = 0; k < r.candidates.size(); ++k)
      if (r.candidates[k] == o.best_fixed) out += rate_text(o.routines[k]);
    out += "\n";
    std::snprintf(line, sizeof line, "  %-9s %6s  %-28s %-32s %-32s %s\n", "zone", "kicks", "routine", "its screen rate",
                  "planner there", "score");
    out += line;
    for (const auto& zr : o.zones)
      for (std::size_t i = 0; i < zr.routines.size(); ++i) {
        std::snprintf(line, sizeof line, "  %-9s %6s  %-28s %-32s %-32s %s\n", i ? "" : plan::zone_name(zr.zone),
                      i ? "" : std::to_string(zr.kicks).c_str(), zr.routines[i].c_str(), rate_text(zr.counts[i]).c_str(),
                      i ? "" : rate_text(zr.planner).c_str(), pct(zr.scores[i]).c_str());
        out += line;
      }
    for (const auto& f : o.formations) {
      std::snprintf(line, sizeof line, "  %-9s %6s  %-28s %-32s %-32s %s\n", plan::zone_name(f.zone),
                    std::to_string(f.kicks).c_str(), f.routine.c_str(), rate_text(f.counts).c_str(),
                    ("against " + f.formation).c_str(), pct(f.score).c_str());
      out += line;
    }
    if (o.confirmed)
      out += "  confirmation: table " + rate_text(o.confirm_table) + ", planner " + rate_text(o.confirm_planner) +
             ", fixed:" + o.best_fixed + " " + rate_text(o.confirm_fixed) + "\n";
    out += "  -> " + std::string(o.chosen ? "written: " : "not written: ") + o.reason +
           (o.file.empty() ? "" : " -> " + o.file) + "\n\n";
  }
  return out;
}

json routine_result_json(const RoutineLearnResult& r) {
  auto cj = [](const OutcomeCounts& c) { return json{{"kicks", c.total()}, {"goals", c.goals()}}; };
  json opps = json::array();
  for (const auto& o : r.opponents) {
    json routines = json::object();
    for (std::size_t k = 0; k < r.candidates.size(); ++k) routines[r.candidates[k]] = cj(o.routines[k]);
    json zones = json::array();
    for (const auto& zr : o.zones) {
      json rs = json::array();
      for (std::size_t i = 0; i < zr.routines.size(); ++i)
        rs.push_back({{"routine", zr.routines[i]}, {"score", zr.scores[i]}, {"screen", cj(zr.counts[i])}});
      zones.push_back({{"zone", plan::zone_name(zr.zone)}, {"kicks", zr.kicks}, {"planner", cj(zr.planner)}, {"routines", rs}});
    }
    json e = {{"opponent", o.opponent}, {"planner", cj(o.planner)}, {"routines", routines},
              {"best_fixed", o.best_fixed}, {"zones", zones},     {"table_screen", cj(o.table_screen)},
              {"chosen", o.chosen},         {"reason", o.reason}};
    if (o.confirmed)
      e["confirmation"] = {{"planner", cj(o.confirm_planner)}, {"table", cj(o.confirm_table)},
                           {"fixed", cj(o.confirm_fixed)},     {"won", o.wins},
                           {"lost", o.losses},                 {"p", o.p},
                           {"won_vs_fixed", o.wins_fixed},     {"lost_vs_fixed", o.losses_fixed}};
    if (!o.formations.empty()) {
      json fs = json::array();
      for (const auto& f : o.formations)
        fs.push_back({{"zone", plan::zone_name(f.zone)}, {"formation", f.formation}, {"kicks", f.kicks},
                      {"routine", f.routine}, {"score", f.score}, {"screen", cj(f.counts)}});
      e["formations"] = fs;
    }
    if (o.chosen) e["zone_routines"] = zone_table_json(o);
    if (o.chosen && !o.formations.empty()) e["formation_routines"] = formation_table_json(o);
    opps.push_back(e);
  }
  return {{"config", r.config}, {"opponents", opps}};
}

}  // namespace sslkit::eval
