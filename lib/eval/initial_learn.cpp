#include "eval/initial_learn.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include "core/diag.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "eval/kick_sim.hpp"
#include "eval/learn_common.hpp"
#include "eval/report.hpp"

namespace sslkit::eval {

namespace {

using nlohmann::json;
using learn::pct;
using learn::pval;
using learn::rate_text;
using learn::signed_points;

// Written at the start of every learned file's description: marks files this learner may
// replace or remove (write_learned never deletes anything else).
constexpr const char* kLearnedMark = "Learned by ssl-evaluate learn-initial";

std::string default_book_path() { return std::string(SSLKIT_DATA_DIR) + "/routines/routines.json"; }

std::set<std::string> receiving_roles(const plan::RoutineBook& book) {
  std::set<std::string> s;
  for (const auto& r : book.routines)
    for (const auto& role : r.roles)
      if (role.receives()) s.insert(role.name);
  return s;
}

json action_json(const plan::InitialAction& a) {
  json e = {{"type", plan::action_type_name(a.type)}};
  if (!a.role.empty()) e["role"] = a.role;
  return e;
}

// Paired comparison of a candidate's cell with the planner's (same kick indices, same seeds).
CandidateResult compare(const plan::InitialAction& a, const Cell& planner, const Cell& cand) {
  CandidateResult c;
  c.action = a;
  c.counts = cand.counts();
  learn::Paired p = learn::paired(planner, cand);
  c.wins = p.wins;
  c.losses = p.losses;
  c.p = mcnemar_one_sided(c.wins, c.losses);
  c.p_adjusted = c.p;
  return c;
}

}  // namespace

std::vector<plan::InitialAction> default_candidates(const plan::RoutineBook& book, unsigned roles) {
  using plan::ActionType;
  std::vector<plan::InitialAction> out;
  for (ActionType t : {ActionType::kPass, ActionType::kLob, ActionType::kShoot, ActionType::kDribble, ActionType::kWait})
    out.push_back({t, ""});
  // Receiving roles by the number of routines they occur in (a role seen in one routine only
  // is a routine choice in disguise, not a per-opponent habit).
  std::map<std::string, int> count;
  for (const auto& r : book.routines) {
    std::set<std::string> in;
    for (const auto& role : r.roles)
      if (role.receives()) in.insert(role.name);
    for (const auto& n : in) ++count[n];
  }
  std::vector<std::pair<int, std::string>> by;
  for (const auto& [n, k] : count) by.push_back({-k, n});
  std::sort(by.begin(), by.end());
  for (std::size_t i = 0; i < std::min<std::size_t>(roles, by.size()); ++i) {
    out.push_back({ActionType::kPass, by[i].second});
    out.push_back({ActionType::kLob, by[i].second});
  }
  return out;
}

plan::InitialAction parse_candidate(const std::string& text, const plan::RoutineBook& book, const std::string& where) {
  std::string type = text, role;
  if (auto p = text.find('('); p != std::string::npos) {
    if (text.back() != ')') throw UsageError("expected TYPE or TYPE(ROLE), got '" + text + "'", where);
    type = text.substr(0, p);
    role = text.substr(p + 1, text.size() - p - 2);
    if (role.empty()) throw UsageError("empty role in '" + text + "'", where);
  } else if (auto c = text.find(':'); c != std::string::npos) {
    type = text.substr(0, c);
    role = text.substr(c + 1);
    if (role.empty()) throw UsageError("empty role in '" + text + "'", where);
  }
  // lib/plan's parser decides which types exist (the same one --initial-action files go through).
  json a = {{"type", type}};
  if (!role.empty()) a["role"] = role;
  plan::InitialAction ia;
  try {
    ia = plan::OpponentConfig::from_json(json{{"initial_action", a}}, where).initial;
  } catch (const DataError& e) {
    throw UsageError("unknown initial action '" + text + "' (pass, lob, shoot, dribble, wait; pass/lob may name a "
                     "receiving role: pass(far-post))",
                     where);
  }
  if (!ia.forced()) throw UsageError("'" + text + "' is no initial action (the plain planner is always played)", where);
  if (!role.empty()) {
    if (ia.type != plan::ActionType::kPass && ia.type != plan::ActionType::kLob)
      throw UsageError("only pass and lob take a role: '" + text + "'", where);
    if (!receiving_roles(book).count(role))
      throw UsageError("no routine of the book has a receiving role '" + role + "'", where);
  }
  return ia;
}

double mcnemar_one_sided(std::uint64_t b, std::uint64_t c) {
  const std::uint64_t n = b + c;
  if (n == 0 || b == 0) return 1.0;
  // Sum of the binomial tail in log space (n may be large; every term underflows alone).
  const double ln_half_n = static_cast<double>(n) * std::log(0.5);
  const double lg_n1 = std::lgamma(static_cast<double>(n) + 1);
  double maxl = -INFINITY;
  std::vector<double> l;
  l.reserve(static_cast<std::size_t>(n - b + 1));
  for (std::uint64_t k = b; k <= n; ++k) {
    double v = lg_n1 - std::lgamma(static_cast<double>(k) + 1) - std::lgamma(static_cast<double>(n - k) + 1) + ln_half_n;
    l.push_back(v);
    maxl = std::max(maxl, v);
  }
  double s = 0;
  for (double v : l) s += std::exp(v - maxl);
  return std::min(1.0, std::exp(maxl + std::log(s)));
}

LearnResult learn_initial_actions(const LearnOptions& o, const SimulatorMaker& make_in) {
  if (!(o.alpha > 0 && o.alpha < 1)) throw UsageError("--alpha must be in (0, 1)", "--alpha");
  if (!(o.min_gain >= 0 && o.min_gain < 1)) throw UsageError("--min-gain must be in [0, 1)", "--min-gain");
  BatchOptions bo = o.batch;
  bo.policies = "planner";
  bo.initial_actions.clear();
  bo.shard.clear();
  const BatchConfig base = make_batch_config(bo);

  const std::string book_path = bo.routines.empty() ? default_book_path() : bo.routines;
  const plan::RoutineBook book = plan::RoutineBook::load(book_path, base.rules);
  std::vector<plan::InitialAction> cands;
  if (o.candidates.empty()) {
    cands = default_candidates(book, o.roles);
  } else {
    std::set<std::string> seen;
    for (const auto& t : o.candidates) {
      plan::InitialAction a = parse_candidate(t, book, "--candidates");
      if (!seen.insert(a.describe()).second) throw UsageError("candidate '" + t + "' given twice", "--candidates");
      cands.push_back(a);
    }
  }
  if (cands.empty()) throw UsageError("no candidate initial actions", "--candidates");

  SimulatorMaker make = make_in;
  if (!make) make = [bo](const BatchConfig& c) { return make_kick_simulator(c, make_kick_settings(bo, c)); };

  std::atomic<std::uint64_t> played{0};
  auto counted = [&](const BatchConfig& c) { return learn::counted(make(c), &played); };
  RunOptions ro;
  ro.threads = bo.threads;
  ro.progress = false;  // one bar over all batches (below)
  const std::uint64_t total = std::uint64_t{base.kicks} * base.opponents.size() * (1 + cands.size());
  std::vector<Report> reps;
  {
    learn::ProgressMonitor monitor(bo.progress, total, &played, "learn-initial screen");
    reps.push_back(run_batch(base, counted(base), ro));
    for (const auto& a : cands) {
      // Every opponent gets this candidate; planner+initial shares the planner's kick seeds.
      BatchConfig cfg = base;
      Policy p;
      p.kind = Policy::Kind::kPlannerInitial;
      cfg.policies = {p};
      json ia = json::object();
      for (const auto& opp : cfg.opponents) ia[opp.name] = action_json(a);
      cfg.extra["initial_actions"] = ia;
      reps.push_back(run_batch(cfg, counted(cfg), ro));
    }
  }

  LearnResult res;
  res.config = base.to_json();
  json cj = json::array();
  for (const auto& a : cands) cj.push_back(a.describe());
  const std::uint32_t confirm_kicks = o.confirm_kicks.value_or(base.kicks);
  res.config["learner"] = {{"candidates", cj},
                           {"alpha", o.alpha},
                           {"min_gain", o.min_gain},
                           {"confirm_kicks", confirm_kicks},
                           {"confirm_seed", confirm_seed(base.seed)},
                           {"test", confirm_kicks ? "screen selects the most goals; exact one-sided McNemar on the "
                                                    "paired kicks of a fresh confirmation batch"
                                                  : "exact one-sided McNemar on the paired screen kicks, Bonferroni "
                                                    "over the candidates"}};
  const double K = static_cast<double>(cands.size());
  for (const auto& opp : base.opponents) {
    OpponentLearnResult r;
    r.opponent = opp.name;
    const Cell* pc = reps[0].find(opp.name, "planner");
    if (!pc) throw Error("internal: no planner cell for " + opp.name);
    r.planner = pc->counts();
    for (std::size_t k = 0; k < cands.size(); ++k) {
      const Cell* cc = reps[k + 1].find(opp.name, "planner+initial");
      if (!cc) throw Error("internal: no planner+initial cell for " + opp.name);
      CandidateResult c = compare(cands[k], *pc, *cc);
      c.p_adjusted = std::min(1.0, c.p * K);
      r.candidates.push_back(c);
    }
    for (std::size_t k = 0; k < r.candidates.size(); ++k) {
      if (r.best < 0) {
        r.best = static_cast<int>(k);
        continue;
      }
      const auto& b = r.candidates[static_cast<std::size_t>(r.best)];
      const auto& c = r.candidates[k];
      if (c.counts.goals() > b.counts.goals() || (c.counts.goals() == b.counts.goals() && c.p < b.p))
        r.best = static_cast<int>(k);
    }
    res.opponents.push_back(r);
  }

  // Confirmation: fresh kicks for the planner and each opponent's screen winner (one batch,
  // each opponent with its own action), only where the screen showed a gain.
  if (confirm_kicks > 0) {
    BatchConfig cc = base;
    cc.seed = confirm_seed(base.seed);
    cc.kicks = confirm_kicks;
    cc.opponents.clear();
    json ia = json::object();
    for (std::size_t i = 0; i < res.opponents.size(); ++i) {
      const auto& r = res.opponents[i];
      const auto& b = r.candidates[static_cast<std::size_t>(r.best)];
      if (b.counts.goals() <= r.planner.goals()) continue;
      cc.opponents.push_back(base.opponents[i]);
      ia[r.opponent] = action_json(b.action);
    }
    if (!cc.opponents.empty()) {
      Policy p0, p1;
      p0.kind = Policy::Kind::kPlanner;
      p1.kind = Policy::Kind::kPlannerInitial;
      cc.policies = {p0, p1};
      cc.extra["initial_actions"] = ia;
      played = 0;
      Report rep;
      {
        learn::ProgressMonitor monitor(bo.progress, std::uint64_t{confirm_kicks} * cc.opponents.size() * 2, &played,
                                "confirm");
        rep = run_batch(cc, counted(cc), ro);
      }
      for (auto& r : res.opponents) {
        const Cell* c0 = rep.find(r.opponent, "planner");
        const Cell* c1 = rep.find(r.opponent, "planner+initial");
        if (!c0 || !c1) continue;
        r.confirmed = true;
        r.confirm_planner = c0->counts();
        r.confirm = compare(r.candidates[static_cast<std::size_t>(r.best)].action, *c0, *c1);
      }
    }
  }

  for (auto& r : res.opponents) {
    const auto& b = r.candidates[static_cast<std::size_t>(r.best)];
    const double gain = b.counts.rate() - r.planner.rate();
    const std::string screen = b.action.describe() + " " + signed_points(gain) + " points, p = " + pval(b.p) +
                               " x " + std::to_string(cands.size()) + " = " + pval(b.p_adjusted);
    if (gain <= 0) {
      r.reason = "no candidate scores more than the planner (best " + screen + ")";
    } else if (confirm_kicks == 0) {
      if (gain < o.min_gain)
        r.reason = "best " + screen + ": gain below --min-gain " + pct(o.min_gain) + " points";
      else if (!(b.p_adjusted < o.alpha))
        r.reason = "best " + screen + ": not significant at alpha " + pval(o.alpha);
      else
        r.chosen = true, r.reason = screen + " < alpha " + pval(o.alpha);
    } else {
      const double cg = r.confirm.counts.rate() - r.confirm_planner.rate();
      const std::string conf = "confirmation " + signed_points(cg) + " points on " +
                               std::to_string(r.confirm.counts.total()) + " fresh kicks, p = " + pval(r.confirm.p);
      const std::string what = b.action.describe() + " (screen " + signed_points(gain) + "; " + conf + ")";
      if (cg <= 0)
        r.reason = "best " + what + ": not confirmed";
      else if (cg < o.min_gain)
        r.reason = "best " + what + ": gain below --min-gain " + pct(o.min_gain) + " points";
      else if (!(r.confirm.p < o.alpha))
        r.reason = "best " + what + ": not significant at alpha " + pval(o.alpha);
      else
        r.chosen = true, r.reason = what + " < alpha " + pval(o.alpha);
    }
  }
  return res;
}

std::uint64_t confirm_seed(std::uint64_t training_seed) {
  // A fixed key: the confirmation kicks never coincide with the training kicks of this seed.
  return Rng::derive(training_seed, name_key("learn-initial confirmation")).next();
}

std::string learned_file_name(const std::string& opponent) { return learn::file_name(opponent); }

std::string learned_file_text(const LearnResult& r, const OpponentLearnResult& o) {
  if (!o.chosen || o.best < 0) throw Error("internal: no chosen action for " + o.opponent);
  const auto& b = o.candidates[static_cast<std::size_t>(o.best)];
  const std::string hash = learn::model_hash(r.config, o.opponent);
  std::string desc = std::string(kLearnedMark) + " (seed " + std::to_string(r.config.value("seed", 0ull)) + ", " +
                     r.config.value("mode", std::string("?")) + " mode, rules " +
                     r.config.value("rules", std::string("?")) + ", model hash " + hash + "). Screen (" +
                     std::to_string(o.candidates.size()) + " candidates x " + std::to_string(o.planner.total()) +
                     " kicks): " + b.action.describe() + " " + rate_text(b.counts) + " vs planner " +
                     rate_text(o.planner) + ", " + std::to_string(b.wins) + " kicks won / " + std::to_string(b.losses) +
                     " lost";
  if (o.confirmed)
    desc += ". Confirmation (" + std::to_string(o.confirm.counts.total()) + " fresh kicks, seed " +
            std::to_string(r.config["learner"].value("confirm_seed", 0ull)) + "): " + rate_text(o.confirm.counts) +
            " vs planner " + rate_text(o.confirm_planner) + ", " + std::to_string(o.confirm.wins) + " won / " +
            std::to_string(o.confirm.losses) + " lost, exact one-sided McNemar p = " + pval(o.confirm.p) + ".";
  else
    desc += "; exact one-sided McNemar p = " + pval(b.p) + ", x " + std::to_string(o.candidates.size()) +
            " candidates (Bonferroni) = " + pval(b.p_adjusted) + ".";
  nlohmann::ordered_json a;
  a["type"] = plan::action_type_name(b.action.type);
  if (!b.action.role.empty()) a["role"] = b.action.role;
  return learn::opponent_file_text(o.opponent, desc, "initial_action", a);
}

void write_learned(LearnResult& r, const std::string& dir) {
  learn::write_files(r, dir, learned_file_text, kLearnedMark, "learn-initial");
}

std::string format_learn_table(const LearnResult& r) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-20s %-16s %11s %7s  %-15s %9s  %-8s %s\n", "opponent", "action", "goals/kicks",
                "rate", "Wilson 95 %", "won/lost", "p", "p x K");
  out += line;
  auto row = [&](const std::string& opp, const std::string& act, const OutcomeCounts& c, const CandidateResult* cr) {
    Interval w = c.goal_interval();
    std::string gk = std::to_string(c.goals()) + "/" + std::to_string(c.total());
    std::string iv = "[" + pct(w.lo) + ", " + pct(w.hi) + "]";
    std::string wl = cr ? std::to_string(cr->wins) + "/" + std::to_string(cr->losses) : "";
    std::snprintf(line, sizeof line, "%-20s %-16s %11s %5s %%  %-15s %9s  %-8s %s\n", opp.c_str(), act.c_str(),
                  gk.c_str(), pct(c.rate()).c_str(), iv.c_str(), wl.c_str(), cr ? pval(cr->p).c_str() : "",
                  cr ? pval(cr->p_adjusted).c_str() : "");
    out += line;
  };
  for (const auto& o : r.opponents) {
    row(o.opponent, "planner", o.planner, nullptr);
    for (const auto& c : o.candidates) row("", c.action.describe(), c.counts, &c);
  }
  bool any = false;
  for (const auto& o : r.opponents) any |= o.confirmed;
  if (any) {
    out += "\nconfirmation (fresh kicks, the screen's best candidate only; p not multiplied):\n";
    for (const auto& o : r.opponents) {
      if (!o.confirmed) continue;
      row(o.opponent, "planner", o.confirm_planner, nullptr);
      row("", o.confirm.action.describe(), o.confirm.counts, &o.confirm);
    }
  }
  out += "\n";
  for (const auto& o : r.opponents) {
    if (o.chosen)
      out += o.opponent + ": " + o.reason + (o.file.empty() ? "" : " -> " + o.file) + "\n";
    else
      out += o.opponent + ": no initial action (" + o.reason + ")\n";
  }
  return out;
}

json learn_result_json(const LearnResult& r) {
  json opps = json::array();
  for (const auto& o : r.opponents) {
    json cs = json::array();
    for (const auto& c : o.candidates)
      cs.push_back({{"action", action_json(c.action)},
                    {"kicks", c.counts.total()},
                    {"goals", c.counts.goals()},
                    {"won", c.wins},
                    {"lost", c.losses},
                    {"p", c.p},
                    {"p_adjusted", c.p_adjusted}});
    json e = {{"opponent", o.opponent},
              {"planner", {{"kicks", o.planner.total()}, {"goals", o.planner.goals()}}},
              {"candidates", cs},
              {"chosen", o.chosen},
              {"reason", o.reason}};
    if (o.confirmed)
      e["confirmation"] = {{"action", action_json(o.confirm.action)},
                           {"planner", {{"kicks", o.confirm_planner.total()}, {"goals", o.confirm_planner.goals()}}},
                           {"kicks", o.confirm.counts.total()},
                           {"goals", o.confirm.counts.goals()},
                           {"won", o.confirm.wins},
                           {"lost", o.confirm.losses},
                           {"p", o.confirm.p}};
    if (o.chosen) e["initial_action"] = action_json(o.candidates[static_cast<std::size_t>(o.best)].action);
    opps.push_back(e);
  }
  return {{"config", r.config}, {"opponents", opps}};
}

}  // namespace sslkit::eval
