// ssl-evaluate learn-initial (lib/eval/initial_learn): candidates, the paired test, the choice,
// the written opponent files, determinism and bad input.
#include "eval/initial_learn.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include <unistd.h>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "eval/batch.hpp"

namespace sslkit::eval {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& tag) {
  fs::path p = fs::temp_directory_path() / ("sslkit-learn-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p.string();
}

plan::RoutineBook book() {
  return plan::RoutineBook::load(std::string(SSLKIT_SOURCE_DIR) + "/data/routines/routines.json",
                                 RuleSet::rules_2017());
}

// A kick simulator with known goal probabilities per opponent and initial action. Both the
// planner and planner+initial draw u from the (shared) kick seed, as paired kicks do: a kick
// is a goal when u < p(action), so a better action scores on a superset of the kicks.
class FakeSimulator : public KickSimulator {
 public:
  using Table = std::map<std::string, std::map<std::string, double>>;  // opponent -> action -> p
  FakeSimulator(Table p, nlohmann::json initial) : p_(std::move(p)), initial_(std::move(initial)) {}
  KickResult play(const KickSetup& k) override {
    std::string act = "planner";
    const std::string& opp = k.opponent->name;
    if (k.policy->kind == Policy::Kind::kPlannerInitial && initial_.contains(opp)) {
      act = initial_[opp]["type"].get<std::string>();
      if (initial_[opp].contains("role")) act += "(" + initial_[opp]["role"].get<std::string>() + ")";
    }
    double p = 0.1;
    if (auto o = p_.find(opp); o != p_.end())
      if (auto a = o->second.find(act); a != o->second.end()) p = a->second;
    KickResult r;
    r.outcome = Rng(k.kick_seed).uniform() < p ? Outcome::kGoal : Outcome::kSaved;
    return r;
  }

 private:
  Table p_;
  nlohmann::json initial_;
};

// only_seed: the table holds only for batches of that seed (elsewhere every action is the
// planner's 10 %): a "gain" that exists in the training kicks alone.
SimulatorMaker fake(FakeSimulator::Table t, std::optional<std::uint64_t> only_seed = {}) {
  return [t, only_seed](const BatchConfig& c) -> SimulatorFactory {
    nlohmann::json ia = c.extra.contains("initial_actions") ? c.extra["initial_actions"] : nlohmann::json::object();
    FakeSimulator::Table tt = only_seed && c.seed != *only_seed ? FakeSimulator::Table{} : t;
    return [tt, ia] { return std::make_unique<FakeSimulator>(tt, ia); };
  };
}

LearnOptions options(std::uint32_t kicks, std::vector<std::string> candidates) {
  LearnOptions o;
  o.batch.opponents = {"builtin:zonal", "builtin:wall-heavy"};
  o.batch.kicks = kicks;
  o.batch.seed = 5;
  o.batch.fast = true;
  o.batch.threads = 2;
  o.batch.progress = false;
  o.candidates = std::move(candidates);
  return o;
}

TEST(EvalLearnInitial, McNemarExactTail) {
  EXPECT_DOUBLE_EQ(mcnemar_one_sided(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_one_sided(0, 7), 1.0);
  EXPECT_NEAR(mcnemar_one_sided(5, 0), 1.0 / 32, 1e-12);
  EXPECT_NEAR(mcnemar_one_sided(4, 1), 6.0 / 32, 1e-12);        // P(X >= 4), n = 5
  EXPECT_NEAR(mcnemar_one_sided(10, 10), 0.5880985260009766, 1e-9);  // P(X >= 10), n = 20
  double big = mcnemar_one_sided(600, 400);                     // z ~ 6.3: tiny but not 0
  EXPECT_GT(big, 0.0);
  EXPECT_LT(big, 1e-8);
  EXPECT_LT(mcnemar_one_sided(30, 10), mcnemar_one_sided(30, 20));
}

TEST(EvalLearnInitial, DefaultCandidatesAreTheTypesAndTheMostCommonRoles) {
  auto c = default_candidates(book(), 2);
  ASSERT_EQ(c.size(), 9u);
  std::vector<std::string> names;
  for (const auto& a : c) names.push_back(a.describe());
  EXPECT_EQ(names[0], "pass");
  EXPECT_EQ(names[4], "wait");
  // far-post and forward receive in the most routines of the built-in book.
  EXPECT_EQ(names[5], "pass(far-post)");
  EXPECT_EQ(names[6], "lob(far-post)");
  EXPECT_EQ(names[7], "pass(forward)");
  EXPECT_EQ(default_candidates(book(), 0).size(), 5u);
}

TEST(EvalLearnInitial, ParsesCandidatesAndRefusesBadOnes) {
  auto b = book();
  EXPECT_EQ(parse_candidate("lob", b, "x").type, plan::ActionType::kLob);
  auto p = parse_candidate("pass(far-post)", b, "x");
  EXPECT_EQ(p.type, plan::ActionType::kPass);
  EXPECT_EQ(p.role, "far-post");
  EXPECT_EQ(parse_candidate("lob:near-post", b, "x").role, "near-post");
  EXPECT_THROW(parse_candidate("jump", b, "x"), UsageError);
  EXPECT_THROW(parse_candidate("any", b, "x"), UsageError);
  EXPECT_THROW(parse_candidate("shoot(far-post)", b, "x"), UsageError);
  EXPECT_THROW(parse_candidate("pass(no-such-role)", b, "x"), UsageError);
  EXPECT_THROW(parse_candidate("pass(", b, "x"), UsageError);
  EXPECT_THROW(parse_candidate("pass:", b, "x"), UsageError);
  EXPECT_THROW(parse_candidate("", b, "x"), UsageError);
}

TEST(EvalLearnInitial, BadOptionsAreUsageErrors) {
  auto t = fake({});
  auto o = options(10, {"lob", "lob"});
  EXPECT_THROW(learn_initial_actions(o, t), UsageError);  // duplicate
  o = options(10, {"lob"});
  o.alpha = 0;
  EXPECT_THROW(learn_initial_actions(o, t), UsageError);
  o.alpha = 1.5;
  EXPECT_THROW(learn_initial_actions(o, t), UsageError);
  o = options(10, {"lob"});
  o.min_gain = -0.1;
  EXPECT_THROW(learn_initial_actions(o, t), UsageError);
  o = options(0, {"lob"});
  EXPECT_THROW(learn_initial_actions(o, t), UsageError);
  o = options(10, {"lob"});
  o.batch.opponents = {"builtin:no-such-model"};
  EXPECT_ANY_THROW(learn_initial_actions(o, t));
  o = options(10, {"kick-harder"});
  EXPECT_THROW(learn_initial_actions(o, t), UsageError);
}

TEST(EvalLearnInitial, PicksTheClearlyBetterActionOnlyWhereThereIsAGap) {
  // zonal leaves a gap for a chip (50 % vs 10 %); pass helps a bit (20 %); shoot is worse.
  // wall-heavy: every action is the planner's 10 %.
  FakeSimulator::Table t = {{"zonal", {{"lob", 0.5}, {"pass", 0.2}, {"shoot", 0.05}}}};
  LearnResult r = learn_initial_actions(options(120, {"pass", "shoot", "lob", "dribble"}), fake(t));
  ASSERT_EQ(r.opponents.size(), 2u);
  const auto& z = r.opponents[0];
  EXPECT_EQ(z.opponent, "zonal");
  ASSERT_EQ(z.candidates.size(), 4u);
  EXPECT_EQ(z.planner.total(), 120u);
  ASSERT_EQ(z.best, 2);
  EXPECT_TRUE(z.chosen) << z.reason;
  const auto& lob = z.candidates[2];
  EXPECT_GT(lob.counts.goals(), 40u);
  EXPECT_EQ(lob.losses, 0u);  // paired: a lob kick scores wherever the planner's does
  EXPECT_LT(lob.p_adjusted, 1e-6);
  EXPECT_NEAR(lob.p_adjusted, 4 * lob.p, 1e-15);
  EXPECT_LT(z.candidates[1].counts.goals(), z.planner.goals() + 1);  // shoot never beats it
  // Confirmed on fresh kicks (another seed, so other kicks than the screen's).
  ASSERT_TRUE(z.confirmed);
  EXPECT_EQ(z.confirm.action.describe(), "lob");
  EXPECT_EQ(z.confirm.counts.total(), 120u);
  EXPECT_GT(z.confirm.counts.goals(), z.confirm_planner.goals() + 20);
  EXPECT_LT(z.confirm.p, 1e-6);
  EXPECT_NE(z.confirm.counts.goals(), lob.counts.goals()) << "the confirmation replayed the screen's kicks";
  const auto& w = r.opponents[1];
  EXPECT_EQ(w.opponent, "wall-heavy");
  EXPECT_FALSE(w.chosen) << w.reason;
  EXPECT_FALSE(w.confirmed) << "no screen gain, nothing to confirm";
  for (const auto& c : w.candidates) EXPECT_EQ(c.counts.goals(), w.planner.goals());

  std::string dir = temp_dir("gap");
  write_learned(r, dir);
  EXPECT_TRUE(fs::exists(dir + "/zonal.json"));
  EXPECT_FALSE(fs::exists(dir + "/wall-heavy.json"));
  EXPECT_EQ(r.opponents[0].file, dir + "/zonal.json");
  // The file is an opponent configuration: lib/plan's loader and run --initial-action read it.
  plan::OpponentConfig oc = plan::OpponentConfig::load(dir + "/zonal.json");
  EXPECT_EQ(oc.name, "zonal");
  EXPECT_EQ(oc.initial.type, plan::ActionType::kLob);
  BatchOptions bo;
  bo.opponents = {"builtin:zonal", "builtin:wall-heavy"};
  bo.policies = "planner";
  bo.fast = true;
  bo.initial_actions = {dir + "/zonal.json"};
  BatchConfig cfg = make_batch_config(bo);
  EXPECT_EQ(cfg.extra["initial_actions"]["zonal"]["type"], "lob");
  EXPECT_FALSE(cfg.extra["initial_actions"].contains("wall-heavy"));
  std::string table = format_learn_table(r);
  EXPECT_NE(table.find("zonal: lob"), std::string::npos) << table;
  EXPECT_NE(table.find("wall-heavy: no initial action"), std::string::npos) << table;
  fs::remove_all(dir);
}

TEST(EvalLearnInitial, ASmallGainIsNotSignificantAndAMarginCanBeRequired) {
  // 13 % vs 10 % over 100 kicks: the best candidate, but far from significant.
  FakeSimulator::Table t = {{"zonal", {{"lob", 0.13}}}};
  auto o = options(100, {"lob", "pass"});
  o.confirm_kicks = 0;  // the screen alone, Bonferroni x 2
  LearnResult r = learn_initial_actions(o, fake(t));
  EXPECT_EQ(r.opponents[0].best, 0);
  EXPECT_GT(r.opponents[0].candidates[0].counts.goals(), r.opponents[0].planner.goals());
  EXPECT_FALSE(r.opponents[0].confirmed);
  EXPECT_FALSE(r.opponents[0].chosen) << r.opponents[0].reason;
  EXPECT_NE(r.opponents[0].reason.find("not significant"), std::string::npos);
  o.confirm_kicks.reset();  // with the confirmation (100 fresh kicks): still not significant
  r = learn_initial_actions(o, fake(t));
  EXPECT_TRUE(r.opponents[0].confirmed);
  EXPECT_FALSE(r.opponents[0].chosen) << r.opponents[0].reason;
  // A clear gain that is smaller than --min-gain is refused too.
  t = {{"zonal", {{"lob", 0.5}}}};
  o = options(100, {"lob"});
  o.min_gain = 0.6;
  r = learn_initial_actions(o, fake(t));
  EXPECT_FALSE(r.opponents[0].chosen);
  EXPECT_NE(r.opponents[0].reason.find("min-gain"), std::string::npos);
  o.min_gain = 0.2;
  EXPECT_TRUE(learn_initial_actions(o, fake(t)).opponents[0].chosen);
}

TEST(EvalLearnInitial, NoGapWritesNothingAndRemovesOnlyItsOwnStaleFile) {
  std::string dir = temp_dir("nogap");
  // An earlier learned file for zonal (its description carries the learner's mark) and a
  // hand-written one for wall-heavy.
  FakeSimulator::Table gap = {{"zonal", {{"lob", 0.6}}}, {"wall-heavy", {{"lob", 0.6}}}};
  LearnResult first = learn_initial_actions(options(60, {"lob"}), fake(gap));
  ASSERT_TRUE(first.opponents[0].chosen);
  write_learned(first, dir);
  ASSERT_TRUE(fs::exists(dir + "/zonal.json"));
  {
    std::ofstream(dir + "/wall-heavy.json") << R"({"name": "wall-heavy", "initial_action": {"type": "pass"}})";
  }
  LearnResult r = learn_initial_actions(options(60, {"lob", "pass"}), fake({}));
  for (const auto& o : r.opponents) EXPECT_FALSE(o.chosen) << o.reason;
  write_learned(r, dir);
  EXPECT_FALSE(fs::exists(dir + "/zonal.json")) << "stale learned file kept";
  EXPECT_TRUE(fs::exists(dir + "/wall-heavy.json")) << "a user's file was removed";
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  EXPECT_EQ(n, 1u);  // no temp files left
  fs::remove_all(dir);
  // A fresh directory stays empty.
  write_learned(r, dir);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(EvalLearnInitial, TheConfirmationRejectsAGainOfTheTrainingKicksOnly) {
  // lob scores 50 % in the training seed's kicks only: the screen picks it, fresh kicks show
  // no gain, so nothing is chosen. Without the confirmation the screen alone is fooled.
  FakeSimulator::Table t = {{"zonal", {{"lob", 0.5}}}};
  auto o = options(100, {"lob", "pass"});
  ASSERT_NE(confirm_seed(o.batch.seed), o.batch.seed);
  LearnResult r = learn_initial_actions(o, fake(t, o.batch.seed));
  const auto& z = r.opponents[0];
  EXPECT_EQ(z.best, 0);
  EXPECT_LT(z.candidates[0].p_adjusted, 1e-6);  // a "clear" screen gain
  ASSERT_TRUE(z.confirmed);
  EXPECT_EQ(z.confirm.counts.goals(), z.confirm_planner.goals());
  EXPECT_FALSE(z.chosen) << z.reason;
  EXPECT_NE(z.reason.find("not confirmed"), std::string::npos) << z.reason;
  EXPECT_EQ(r.config["learner"]["confirm_kicks"], 100);
  o.confirm_kicks = 0;
  EXPECT_TRUE(learn_initial_actions(o, fake(t, o.batch.seed)).opponents[0].chosen);
  o.confirm_kicks = 30;  // its own size
  r = learn_initial_actions(o, fake(t));
  EXPECT_EQ(r.opponents[0].confirm.counts.total(), 30u);
  EXPECT_EQ(r.opponents[0].confirm_planner.total(), 30u);
}

TEST(EvalLearnInitial, OutputDirectoryThatIsAFileIsAnError) {
  std::string path = temp_dir("file");
  { std::ofstream(path) << "x"; }
  LearnResult r = learn_initial_actions(options(20, {"lob"}), fake({{"zonal", {{"lob", 0.9}}}}));
  EXPECT_THROW(write_learned(r, path), Error);
  fs::remove(path);
}

TEST(EvalLearnInitial, DeterministicForASeedAndAnyThreadCount) {
  FakeSimulator::Table t = {{"zonal", {{"lob", 0.3}, {"pass", 0.25}}}};
  auto o = options(80, {"lob", "pass"});
  o.batch.threads = 1;
  std::string a = learn_result_json(learn_initial_actions(o, fake(t))).dump();
  o.batch.threads = 3;
  EXPECT_EQ(a, learn_result_json(learn_initial_actions(o, fake(t))).dump());
  o.batch.seed = 6;
  EXPECT_NE(a, learn_result_json(learn_initial_actions(o, fake(t))).dump()) << "the seed is not used";
}

TEST(EvalLearnInitial, RealPlannerTinyBatchIsDeterministicAndPaired) {
  // Through the physics kick simulator and the planner, as `run --fast` plays them.
  LearnOptions o;
  o.batch.opponents = {"builtin:zonal"};
  o.batch.kicks = 2;
  o.batch.seed = 3;
  o.batch.fast = true;
  o.batch.threads = 1;
  o.batch.progress = false;
  o.candidates = {"lob", "shoot"};
  LearnResult r = learn_initial_actions(o);
  ASSERT_EQ(r.opponents.size(), 1u);
  EXPECT_EQ(r.opponents[0].planner.total(), 2u);
  EXPECT_EQ(r.opponents[0].candidates.size(), 2u);
  EXPECT_FALSE(r.opponents[0].chosen);  // 2 kicks can never be significant at x2 candidates
  EXPECT_EQ(r.config["mode"], "fast");
  EXPECT_EQ(r.config["learner"]["candidates"][0], "lob");
  o.batch.threads = 2;
  EXPECT_EQ(learn_result_json(r).dump(), learn_result_json(learn_initial_actions(o)).dump());
}

}  // namespace
}  // namespace sslkit::eval
