#include "eval/runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace sslkit::eval {
namespace {

// A stand-in simulator for testing the runner machinery only: its outcome is a
// pure function of the kick's seeds, and it yields at random so that threads
// finish kicks out of order.
class SeedSimulator : public KickSimulator {
 public:
  explicit SeedSimulator(std::atomic<int>* instances = nullptr) {
    if (instances) ++*instances;
  }
  KickResult play(const KickSetup& k) override {
    Rng rng(k.kick_seed);
    if (rng.chance(0.3)) std::this_thread::yield();
    KickResult r;
    // The restart influences the outcome, as it would in a real game.
    double p = 0.1 + 0.05 * (k.restart.x() > 0) + 0.1 * static_cast<double>(k.policy_index);
    r.outcome = rng.chance(p) ? Outcome::kGoal : kAllOutcomes[1 + rng.below(kOutcomeCount - 1)];
    if (r.outcome == Outcome::kGoal || rng.chance(0.5))
      r.shot_origin = k.restart + Vec2(rng.uniform(0, 2), rng.uniform(-1, 1));
    return r;
  }
};

BatchConfig config(std::uint64_t seed, std::uint32_t kicks) {
  BatchConfig c;
  c.seed = seed;
  c.kicks = kicks;
  for (std::string n : {"wall-heavy", "zonal", "deep-goalie"}) {
    nlohmann::json j = {{"name", n}};
    c.opponents.push_back({n, "test", j, content_hash(j), nullptr});
  }
  c.policies = Policy::parse_list("primitive,planner,fixed:near-post");
  return c;
}

SimulatorFactory factory(std::atomic<int>* instances = nullptr) {
  return [instances] { return std::make_unique<SeedSimulator>(instances); };
}

TEST(EvalRunner, SameSeedSameReportWhateverTheThreadCount) {
  auto cfg = config(11, 60);
  std::string one = report_json_text(run_batch(cfg, factory(), {1, {}, false}));
  for (unsigned threads : {2u, 3u, 8u}) {
    std::atomic<int> instances{0};
    std::string many = report_json_text(run_batch(cfg, factory(&instances), {threads, {}, false}));
    EXPECT_EQ(one, many) << threads << " threads";
    EXPECT_EQ(instances.load(), static_cast<int>(threads));  // one simulator per worker
  }
  EXPECT_NE(one, report_json_text(run_batch(config(12, 60), factory(), {2, {}, false})));
}

TEST(EvalRunner, ShardsMergeIntoTheUnshardedReport) {
  auto cfg = config(5, 41);
  std::string whole = report_json_text(run_batch(cfg, factory(), {2, {}, false}));
  for (std::uint32_t n : {2u, 4u, 7u}) {
    std::vector<Report> parts;
    std::size_t kicks = 0;
    for (std::uint32_t k = 1; k <= n; ++k) {
      parts.push_back(run_batch(cfg, factory(), {k % 3 + 1, Shard{k, n}, false}));
      for (const auto& c : parts.back().cells) kicks += c.kicks.size();
    }
    EXPECT_EQ(kicks, 41u * 3 * 3);
    // Through the file format too, as a CI matrix would do it.
    for (auto& p : parts) p = report_from_json(nlohmann::json::parse(report_json_text(p)), "shard");
    EXPECT_EQ(report_json_text(merge_reports(parts, {})), whole) << n << " shards";
  }
}

TEST(EvalRunner, PoliciesSeeTheSameRestarts) {
  Report r = run_batch(config(3, 30), factory(), {2, {}, false});
  for (const auto& opp : r.opponents()) {
    const Cell* a = r.find(opp, "primitive");
    const Cell* b = r.find(opp, "planner");
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->kicks.size(), 30u);
    for (std::size_t i = 0; i < a->kicks.size(); ++i) {
      EXPECT_EQ(a->kicks[i].restart, b->kicks[i].restart);
      EXPECT_EQ(a->kicks[i].zone, b->kicks[i].zone);
    }
  }
  // ... but different opponents get different restart draws (no accidental correlation).
  EXPECT_NE(r.cells[0].kicks[0].restart, r.cells[3].kicks[0].restart);
  // The configuration echo names everything that determines the result.
  EXPECT_EQ(r.config["seed"], 3);
  EXPECT_EQ(r.config["policies"][2], "fixed:near-post");
  EXPECT_EQ(r.config["opponents"][1]["name"], "zonal");
  EXPECT_EQ(r.config["rules"], "2017");
  EXPECT_TRUE(r.config.contains("restarts"));
}

// kick_setup() is what run_batch hands the simulator (learners look at kicks' scenes with it).
TEST(EvalRunner, KickSetupIsTheSetupTheBatchPlays) {
  class Recording : public KickSimulator {
   public:
    explicit Recording(std::vector<KickSetup>* out, std::mutex* m) : out_(out), m_(m) {}
    KickResult play(const KickSetup& k) override {
      std::lock_guard<std::mutex> lock(*m_);
      out_->push_back(k);
      return {};
    }

   private:
    std::vector<KickSetup>* out_;
    std::mutex* m_;
  };
  auto cfg = config(9, 7);
  std::vector<KickSetup> seen;
  std::mutex m;
  run_batch(cfg, [&] { return std::make_unique<Recording>(&seen, &m); }, {2, {}, false});
  ASSERT_EQ(seen.size(), 7u * 3 * 3);
  for (const auto& k : seen) {
    KickSetup x = kick_setup(cfg, static_cast<std::uint32_t>(k.opponent_index), static_cast<std::uint32_t>(k.policy_index), k.index);
    auto fields = [](const KickSetup& s) { return std::tie(s.opponent, s.policy, s.zone, s.scene_seed, s.kick_seed); };
    EXPECT_TRUE(fields(x) == fields(k)) << k.index;
    EXPECT_EQ(x.restart, k.restart);
  }
  EXPECT_THROW(kick_setup(cfg, 3, 0, 0), Error);
}

TEST(EvalRunner, AddingAnOpponentOrPolicyDoesNotChangeTheOthers) {
  auto small = config(9, 25);
  auto big = small;
  big.policies = Policy::parse_list("primitive,planner,fixed:near-post,random");
  Report a = run_batch(small, factory(), {2, {}, false});
  Report b = run_batch(big, factory(), {2, {}, false});
  for (const auto& c : a.cells) {
    if (c.policy == "fixed:near-post") continue;  // its index changed, so the stand-in differs
    EXPECT_EQ(c.kicks, b.find(c.opponent, c.policy)->kicks) << c.policy << " vs " << c.opponent;
  }
}

class Throwing : public KickSimulator {
 public:
  KickResult play(const KickSetup& k) override {
    if (k.index == 17) throw DataError("broken model", k.opponent->name);
    return {};
  }
};

TEST(EvalRunner, ErrorsStopTheBatch) {
  auto cfg = config(1, 40);
  EXPECT_THROW(run_batch(cfg, [] { return std::make_unique<Throwing>(); }, {2, {}, false}), DataError);
  cfg.opponents.push_back(cfg.opponents[0]);
  EXPECT_THROW(run_batch(cfg, factory(), {1, {}, false}), UsageError);  // duplicate name
  auto none = config(1, 5);
  none.opponents.clear();
  EXPECT_THROW(run_batch(none, factory(), {1, {}, false}), UsageError);
}

TEST(EvalRunner, PolicyListParsing) {
  auto ps = Policy::parse_list("planner,primitive,random,fixed:corner-lob");
  ASSERT_EQ(ps.size(), 4u);
  EXPECT_EQ(ps[3].kind, Policy::Kind::kFixed);
  EXPECT_EQ(ps[3].routine, "corner-lob");
  EXPECT_EQ(ps[3].name(), "fixed:corner-lob");
  for (const char* bad : {"", "planer", "planner,", "fixed:", "planner,planner", ",primitive"})
    EXPECT_THROW(Policy::parse_list(bad), UsageError) << bad;
}

TEST(EvalRunner, ContentHashTracksContent) {
  nlohmann::json a = {{"name", "x"}, {"k", 3}}, b = {{"k", 3}, {"name", "x"}}, c = {{"name", "x"}, {"k", 4}};
  EXPECT_EQ(content_hash(a), content_hash(b));  // key order does not matter
  EXPECT_NE(content_hash(a), content_hash(c));
  EXPECT_EQ(content_hash(a).size(), 16u);
  EXPECT_EQ(name_key(""), 0xcbf29ce484222325ull);  // FNV-1a offset basis
  EXPECT_EQ(name_key("a"), 0xaf63dc4c8601ec8cull);  // published FNV-1a 64 test vector
}

}  // namespace
}  // namespace sslkit::eval
