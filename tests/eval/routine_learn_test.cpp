// ssl-evaluate learn-routines (lib/eval/routine_learn): the per-zone choice with shrinkage, the
// confirmation, the written opponent files (read back by lib/plan and by `run`), determinism
// and bad input.
#include "eval/routine_learn.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include <unistd.h>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "eval/batch.hpp"
#include "eval/report.hpp"
#include "plan/formation.hpp"
#include "eval/kick_sim.hpp"
#include "plan/opponent.hpp"

namespace sslkit::eval {
namespace {

namespace fs = std::filesystem;
using plan::Zone;

std::string temp_dir(const std::string& tag) {
  fs::path p = fs::temp_directory_path() / ("sslkit-routines-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p.string();
}

Cell cell(const std::string& policy, const std::vector<bool>& goals) {
  Cell c;
  c.opponent = "o";
  c.policy = policy;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    KickRecord k;
    k.index = static_cast<std::uint32_t>(i);
    k.outcome = goals[i] ? Outcome::kGoal : Outcome::kSaved;
    c.kicks.push_back(k);
  }
  return c;
}

TEST(EvalLearnRoutines, ChoosesPerZoneAndShrinksThinZonesToThePooledRate) {
  // 12 kicks: 0-4 corner, 5-9 side, 10-11 central.
  std::vector<Zone> z(12, Zone::kCorner);
  for (int i = 5; i < 10; ++i) z[static_cast<std::size_t>(i)] = Zone::kSide;
  z[10] = z[11] = Zone::kCentral;
  //                      corner               side                 central
  Cell a = cell("fixed:a", {1, 1, 1, 1, 0, /**/ 0, 0, 0, 0, 0, /**/ 0, 0});  // corner specialist
  Cell b = cell("fixed:b", {0, 0, 0, 0, 0, /**/ 1, 1, 1, 1, 1, /**/ 0, 0});  // side specialist
  Cell c = cell("fixed:c", {1, 0, 0, 0, 0, /**/ 1, 0, 0, 0, 0, /**/ 1, 0});  // lucky once in central
  Cell p = cell("planner", std::vector<bool>(12, false));
  std::vector<const Cell*> cells = {&a, &b, &c};
  std::vector<std::string> names = {"a", "b", "c"};
  // Over all opponents, b is the routine from the centre (c: 0.1, a: 0.2).
  std::vector<std::map<Zone, double>> pooled = {{{Zone::kCorner, 0.7}, {Zone::kCentral, 0.2}},
                                                {{Zone::kSide, 0.8}, {Zone::kCentral, 0.5}},
                                                {{Zone::kCentral, 0.1}}};

  auto raw = choose_zone_routines(names, cells, p, z, pooled, 0, 2);
  ASSERT_EQ(raw.size(), 3u);  // no own-half kicks: no entry
  EXPECT_EQ(raw[0].zone, Zone::kCorner);
  EXPECT_EQ(raw[0].kicks, 5u);
  EXPECT_EQ(raw[0].routines, (std::vector<std::string>{"a", "c"}));
  EXPECT_EQ(raw[0].counts[0].goals(), 4u);
  EXPECT_DOUBLE_EQ(raw[0].scores[0], 0.8);
  EXPECT_EQ(raw[1].routines.front(), "b");
  EXPECT_EQ(raw[2].zone, Zone::kCentral);
  EXPECT_EQ(raw[2].routines.front(), "c");  // 1 of 2 on its own

  // A prior of 10 kicks: this opponent's two central kicks no longer outweigh the pooled rates.
  auto shrunk = choose_zone_routines(names, cells, p, z, pooled, 10, 1);
  EXPECT_EQ(shrunk[0].routines, (std::vector<std::string>{"a"}));
  EXPECT_EQ(shrunk[1].routines, (std::vector<std::string>{"b"}));
  EXPECT_EQ(shrunk[2].routines, (std::vector<std::string>{"b"}));
  EXPECT_NEAR(shrunk[2].scores[0], (0 + 10 * 0.5) / 12.0, 1e-12);
  std::vector<Zone> short_z(3, Zone::kCorner);
  EXPECT_THROW(choose_zone_routines(names, cells, p, short_z, pooled, 0, 1), Error);
  EXPECT_THROW(choose_zone_routines(names, cells, p, z, {pooled[0]}, 0, 1), Error);
}

// Known goal probabilities per opponent, routine and zone. fixed:R plays R; planner+initial
// plays the first routine its zone table names for the kick's zone (the planner otherwise);
// u comes from the kick seed (planner+initial shares the planner's: paired kicks).
class FakeSimulator : public KickSimulator {
 public:
  using Table = std::map<std::string, std::map<std::string, std::map<Zone, double>>>;
  FakeSimulator(Table t, nlohmann::json zr) : t_(std::move(t)), zr_(std::move(zr)) {}
  KickResult play(const KickSetup& k) override {
    const std::string& opp = k.opponent->name;
    Zone z = plan::classify_zone(k.restart, RuleSet::rules_2017().field);
    std::string r = "planner";
    if (k.policy->kind == Policy::Kind::kFixed) r = k.policy->routine;
    if (k.policy->kind == Policy::Kind::kPlannerInitial && zr_.contains(opp) && zr_[opp].contains(plan::zone_name(z)))
      r = zr_[opp][plan::zone_name(z)][0].get<std::string>();
    double p = 0.1;
    if (auto o = t_.find(opp); o != t_.end())
      if (auto a = o->second.find(r); a != o->second.end())
        if (auto q = a->second.find(z); q != a->second.end()) p = q->second;
    KickResult res;
    res.outcome = Rng(k.kick_seed).uniform() < p ? Outcome::kGoal : Outcome::kSaved;
    return res;
  }

 private:
  Table t_;
  nlohmann::json zr_;
};

SimulatorMaker fake(FakeSimulator::Table t) {
  return [t](const BatchConfig& c) -> SimulatorFactory {
    nlohmann::json zr = c.extra.contains("zone_routines") ? c.extra["zone_routines"] : nlohmann::json::object();
    return [t, zr] { return std::make_unique<FakeSimulator>(t, zr); };
  };
}

RoutineLearnOptions options(std::uint32_t kicks) {
  RoutineLearnOptions o;
  o.batch.opponents = {"builtin:zonal", "builtin:wall-heavy"};
  o.batch.kicks = kicks;
  o.batch.seed = 4;
  o.batch.fast = true;
  o.batch.threads = 2;
  o.batch.progress = false;
  o.candidates = {"corner-short", "side-direct-shot", "central-decoy-shot"};
  return o;
}

// zonal: corner-short is best from the corner, side-direct-shot everywhere else, both far
// above the planner. wall-heavy: every routine and the planner alike (nothing to learn).
FakeSimulator::Table zonal_table() {
  FakeSimulator::Table t;
  for (Zone z : {Zone::kCorner, Zone::kSide, Zone::kCentral, Zone::kOwnHalf}) {
    t["zonal"]["corner-short"][z] = z == Zone::kCorner ? 0.7 : 0.2;
    t["zonal"]["side-direct-shot"][z] = z == Zone::kCorner ? 0.3 : 0.6;
  }
  return t;
}

TEST(EvalLearnRoutines, LearnsTheTableConfirmsItAndWritesAFileTheToolsRead) {
  RoutineLearnOptions o = options(300);
  RoutineLearnResult r = learn_zone_routines(o, fake(zonal_table()));
  ASSERT_EQ(r.opponents.size(), 2u);
  const auto& z = r.opponents[0];
  EXPECT_EQ(z.opponent, "zonal");
  EXPECT_EQ(z.best_fixed, "side-direct-shot");
  ASSERT_EQ(z.zones.size(), 4u);
  for (const auto& zr : z.zones) {
    ASSERT_EQ(zr.routines.size(), 1u);
    EXPECT_EQ(zr.routines[0], zr.zone == Zone::kCorner ? "corner-short" : "side-direct-shot") << plan::zone_name(zr.zone);
  }
  ASSERT_TRUE(z.confirmed);
  EXPECT_EQ(z.confirm_table.total(), 300u);
  EXPECT_GT(z.confirm_table.rate(), z.confirm_planner.rate() + 0.3);
  EXPECT_GT(z.confirm_table.rate(), z.confirm_fixed.rate());  // the corner is worth it
  EXPECT_LT(z.p, 1e-6);
  EXPECT_TRUE(z.chosen) << z.reason;
  EXPECT_FALSE(r.opponents[1].chosen) << r.opponents[1].reason;
  // The screen report keeps every kick of the planner and of every candidate.
  EXPECT_EQ(r.screen.cells.size(), 2u * 4u);
  ASSERT_NE(r.screen.find("zonal", "fixed:corner-short"), nullptr);
  EXPECT_EQ(r.screen.find("zonal", "fixed:corner-short")->kicks.size(), 300u);

  std::string dir = temp_dir("write");
  write_routine_files(r, dir);
  ASSERT_EQ(z.file, dir + "/zonal.json");
  EXPECT_FALSE(fs::exists(dir + "/wall-heavy.json"));
  plan::OpponentConfig oc = plan::OpponentConfig::load(z.file);
  EXPECT_EQ(oc.name, "zonal");
  EXPECT_FALSE(oc.initial.forced());
  ASSERT_EQ(oc.zone_routines.size(), 4u);
  EXPECT_EQ(oc.zone_routines[Zone::kCorner], (std::vector<std::string>{"corner-short"}));
  EXPECT_EQ(oc.zone_routines[Zone::kSide], (std::vector<std::string>{"side-direct-shot"}));

  // `run --initial-action FILE` takes the table into planner+initial's configuration.
  BatchOptions bo;
  bo.opponents = {"builtin:zonal"};
  bo.fast = true;
  bo.policies = "planner";
  bo.initial_actions = {z.file};
  BatchConfig c = make_batch_config(bo);
  ASSERT_TRUE(c.extra.contains("zone_routines"));
  EXPECT_EQ(c.extra["zone_routines"]["zonal"]["corner"], nlohmann::json::array({"corner-short"}));
  EXPECT_EQ(c.policies.back().kind, Policy::Kind::kPlannerInitial);

  // Nothing to learn any more: the file of ours is removed, a user's file is kept.
  RoutineLearnResult none = learn_zone_routines(o, fake({}));
  EXPECT_FALSE(none.opponents[0].chosen);
  write_routine_files(none, dir);
  EXPECT_FALSE(fs::exists(dir + "/zonal.json"));
  std::ofstream(dir + "/zonal.json") << R"({"name": "zonal", "description": "mine"})";
  write_routine_files(none, dir);
  EXPECT_TRUE(fs::exists(dir + "/zonal.json"));
  fs::remove_all(dir);
}

// --generic: one table from the rates pooled over the opponents. From the corner corner-short
// wins on the pool (zonal 0.7, wall-heavy 0.1: 0.4) over side-direct-shot (0.3, 0.35) although
// wall-heavy alone would play side-direct-shot there; elsewhere side-direct-shot wins for both.
TEST(EvalLearnRoutines, GenericLearnsOneTableForEveryOpponentFromThePooledRates) {
  FakeSimulator::Table t = zonal_table();
  for (Zone z : {Zone::kCorner, Zone::kSide, Zone::kCentral, Zone::kOwnHalf}) {
    t["wall-heavy"]["corner-short"][z] = 0.1;
    t["wall-heavy"]["side-direct-shot"][z] = z == Zone::kCorner ? 0.35 : 0.5;
  }
  RoutineLearnOptions o = options(300);
  o.generic = true;
  o.prior_kicks = 0;  // not used: the generic table has no per-opponent rates to shrink
  RoutineLearnResult r = learn_zone_routines(o, fake(t));
  ASSERT_EQ(r.opponents.size(), 1u);
  const auto& g = r.opponents[0];
  EXPECT_EQ(g.opponent, "default");
  EXPECT_EQ(g.planner.total(), 600u);  // both opponents' screen kicks
  EXPECT_EQ(g.best_fixed, "side-direct-shot");
  ASSERT_EQ(g.zones.size(), 4u);
  for (const auto& zr : g.zones)
    EXPECT_EQ(zr.routines.at(0), zr.zone == Zone::kCorner ? "corner-short" : "side-direct-shot") << plan::zone_name(zr.zone);
  ASSERT_TRUE(g.confirmed);
  EXPECT_EQ(g.confirm_table.total(), 600u);
  EXPECT_EQ(g.confirm_planner.total(), 600u);
  EXPECT_GT(g.confirm_table.rate(), g.confirm_planner.rate() + 0.2);
  EXPECT_TRUE(g.chosen) << g.reason;
  EXPECT_TRUE(r.config["learner"]["generic"].get<bool>());

  // One file, default.json, named "default", with the models it was learned on.
  std::string dir = temp_dir("generic");
  write_routine_files(r, dir);
  ASSERT_EQ(g.file, dir + "/default.json");
  std::string text;
  {
    std::ifstream in(g.file);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  EXPECT_NE(text.find("one table for the opponent models zonal "), std::string::npos) << text;
  EXPECT_EQ(plan::OpponentConfig::load(g.file).name, "default");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);  // no per-opponent files
  // Every opponent without a file of its own plays it (a file named "default" is '*=FILE').
  std::ofstream(dir + "/zonal.json") << R"({"name": "zonal", "zone_routines": {"side": ["corner-short"]}})";
  BatchOptions bo;
  bo.opponents = {"builtin:zonal", "builtin:wall-heavy"};
  bo.fast = true;
  bo.policies = "planner";
  bo.initial_actions = {g.file, dir + "/zonal.json"};
  BatchConfig c = make_batch_config(bo);
  EXPECT_EQ(c.extra["zone_routines"]["wall-heavy"]["corner"], nlohmann::json::array({"corner-short"}));
  EXPECT_EQ(c.extra["zone_routines"]["wall-heavy"]["side"], nlohmann::json::array({"side-direct-shot"}));
  EXPECT_EQ(c.extra["zone_routines"]["zonal"], nlohmann::json::parse(R"({"side": ["corner-short"]})"));
  bo.initial_actions = {g.file, "*=" + g.file};
  EXPECT_THROW(make_batch_config(bo), UsageError);
  fs::remove_all(dir);
}

// Goal probabilities by the defence set-up a kick starts against (plan::observe_formation of
// its scene): corner-short scores against three blockers at the ball, side-direct-shot against
// the others; planner+initial plays what its formation or zone table names.
class FormationFake : public KickSimulator {
 public:
  FormationFake(BatchConfig c) : c_(std::move(c)) {}
  KickResult play(const KickSetup& k) override {
    const plan::Formation f = plan::observe_formation(kick_scene(c_, k), c_.rules.field);
    const std::string zone = plan::zone_name(plan::classify_zone(k.restart, c_.rules.field));
    std::string r = "planner";
    if (k.policy->kind == Policy::Kind::kFixed) r = k.policy->routine;
    if (k.policy->kind == Policy::Kind::kPlannerInitial) {
      const nlohmann::json& x = c_.extra;
      const std::string& o = k.opponent->name;
      if (x.contains("formation_routines") && x["formation_routines"][o].contains(zone) &&
          x["formation_routines"][o][zone].contains(f.key()))
        r = x["formation_routines"][o][zone][f.key()][0].get<std::string>();
      else if (x.contains("zone_routines") && x["zone_routines"][o].contains(zone))
        r = x["zone_routines"][o][zone][0].get<std::string>();
    }
    double p = 0.1;
    if (r == "corner-short") p = f.blockers == 3 ? 0.8 : 0.2;
    if (r == "side-direct-shot") p = f.blockers == 3 ? 0.2 : 0.6;
    KickResult res;
    res.outcome = Rng(k.kick_seed).uniform() < p ? Outcome::kGoal : Outcome::kSaved;
    return res;
  }

 private:
  BatchConfig c_;
};

// wall-heavy stands three robots at the ball, zonal one or two: pooled, corner-short wins every
// zone (0.5 vs 0.4); by set-up, side-direct-shot wherever fewer than three block.
TEST(EvalLearnRoutines, FormationsLearnTheRoutinePerDefenceSetUpWithinAZone) {
  RoutineLearnOptions o = options(200);
  o.candidates = {"corner-short", "side-direct-shot"};
  o.generic = true;
  o.formations = true;
  o.prior_kicks = 10;
  SimulatorMaker make = [](const BatchConfig& c) -> SimulatorFactory {
    return [c] { return std::make_unique<FormationFake>(c); };
  };
  RoutineLearnResult r = learn_zone_routines(o, make);
  ASSERT_EQ(r.opponents.size(), 1u);
  const auto& g = r.opponents[0];
  for (const auto& zr : g.zones) EXPECT_EQ(zr.routines.at(0), "corner-short") << plan::zone_name(zr.zone);
  ASSERT_FALSE(g.formations.empty());
  std::uint64_t kicks = 0;
  for (const auto& f : g.formations) {
    EXPECT_EQ(f.routine, "side-direct-shot") << f.formation;
    EXPECT_NE(f.formation.rfind("b3", 0), 0u) << f.formation;  // three blockers: the zone's own choice
    kicks += f.kicks;
  }
  EXPECT_GT(kicks, 150u);  // most of zonal's 200 kicks
  ASSERT_TRUE(g.confirmed);
  EXPECT_GT(g.confirm_table.rate(), 0.6);  // the zone table alone would be ~0.5
  EXPECT_TRUE(g.chosen) << g.reason;
  std::string dir = temp_dir("formations");
  write_routine_files(r, dir);
  plan::OpponentConfig oc = plan::OpponentConfig::load(dir + "/default.json");
  ASSERT_FALSE(oc.formation_routines.empty());
  const auto& first = g.formations.front();
  EXPECT_EQ(oc.routines_for(first.zone, first.formation)->front(), "side-direct-shot");
  fs::remove_all(dir);
  o.generic = false;
  EXPECT_THROW(learn_zone_routines(o, make), UsageError);
}

TEST(EvalLearnRoutines, DeterministicForASeedAndAnyThreadCount) {
  RoutineLearnOptions o = options(60);
  nlohmann::json a = routine_result_json(learn_zone_routines(o, fake(zonal_table())));
  o.batch.threads = 1;
  nlohmann::json b = routine_result_json(learn_zone_routines(o, fake(zonal_table())));
  EXPECT_EQ(a, b);
  o.batch.seed = 5;
  EXPECT_NE(routine_result_json(learn_zone_routines(o, fake(zonal_table()))), a);
  EXPECT_NE(routine_confirm_seed(4), 4u);
  EXPECT_NE(routine_confirm_seed(4), confirm_seed(4));  // not learn-initial's kicks
}

TEST(EvalLearnRoutines, ASavedScreenDecidesAgainWithoutReplayingIt) {
  RoutineLearnOptions o = options(60);
  RoutineLearnResult first = learn_zone_routines(o, fake(zonal_table()));
  const std::string path = temp_dir("screen") + ".json";
  write_text_atomic(path, report_json_text(first.screen));
  // Against a simulator where every routine scores alike a replayed screen would choose
  // otherwise; the saved one gives the first run's table (the confirmation is played anew).
  o.screen_report = path;
  RoutineLearnResult again = learn_zone_routines(o, fake({}));
  EXPECT_EQ(report_json_text(again.screen), report_json_text(first.screen));
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(again.opponents[i].zones.size(), first.opponents[i].zones.size());
    for (std::size_t k = 0; k < first.opponents[i].zones.size(); ++k)
      EXPECT_EQ(again.opponents[i].zones[k].routines, first.opponents[i].zones[k].routines);
  }
  EXPECT_FALSE(again.opponents[0].chosen);  // the confirmation against fake({}) finds no gain
  o.prior_kicks = 1e6;  // another prior on the same kicks: one table for both opponents
  RoutineLearnResult pooled = learn_zone_routines(o, fake(zonal_table()));
  for (std::size_t i = 0; i < pooled.opponents[0].zones.size(); ++i)
    EXPECT_EQ(pooled.opponents[0].zones[i].routines, pooled.opponents[1].zones[i].routines);
  o.batch.kicks = 61;  // not the saved screen's configuration
  EXPECT_THROW(learn_zone_routines(o, fake(zonal_table())), DataError);
  o.batch.kicks = 60;
  o.candidates.pop_back();
  EXPECT_THROW(learn_zone_routines(o, fake(zonal_table())), DataError);
  std::remove(path.c_str());
}

TEST(EvalLearnRoutines, WithoutConfirmationNothingIsChosen) {
  RoutineLearnOptions o = options(60);
  o.confirm_kicks = 0;
  RoutineLearnResult r = learn_zone_routines(o, fake(zonal_table()));
  EXPECT_FALSE(r.opponents[0].confirmed);
  EXPECT_FALSE(r.opponents[0].chosen);
  EXPECT_EQ(r.opponents[0].zones[0].routines[0], "corner-short");  // the screen still reports
}

TEST(EvalLearnRoutines, AGainBelowTheMarginOrNotSignificantIsNotWritten) {
  RoutineLearnOptions o = options(60);
  o.min_gain = 0.9;  // the table's ~+40 points are below a 90-point margin
  RoutineLearnResult r = learn_zone_routines(o, fake(zonal_table()));
  EXPECT_FALSE(r.opponents[0].chosen);
  EXPECT_NE(r.opponents[0].reason.find("--min-gain"), std::string::npos) << r.opponents[0].reason;
  o.min_gain = 0;
  o.confirm_kicks = 2;  // two fresh kicks cannot be significant
  r = learn_zone_routines(o, fake(zonal_table()));
  EXPECT_FALSE(r.opponents[0].chosen);
  EXPECT_NE(r.opponents[0].reason.find("not"), std::string::npos) << r.opponents[0].reason;
}

TEST(EvalLearnRoutines, BadOptionsAreUsageErrors) {
  RoutineLearnOptions o = options(10);
  o.candidates = {"no-such-routine"};
  EXPECT_THROW(learn_zone_routines(o, fake({})), UsageError);
  o.candidates = {"corner-short", "corner-short"};
  EXPECT_THROW(learn_zone_routines(o, fake({})), UsageError);
  o = options(10);
  o.top = 0;
  EXPECT_THROW(learn_zone_routines(o, fake({})), UsageError);
  o = options(10);
  o.prior_kicks = -1;
  EXPECT_THROW(learn_zone_routines(o, fake({})), UsageError);
  o = options(10);
  o.alpha = 1;
  EXPECT_THROW(learn_zone_routines(o, fake({})), UsageError);
}

}  // namespace
}  // namespace sslkit::eval
