// The full chain of ssl-evaluate run (camera model -> fusion -> policy -> radio codec ->
// physics) and the planner+initial policy (--initial-action).
#include "eval/full_chain.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "eval/batch.hpp"
#include "eval/defense_model.hpp"
#include "eval/kick_sim.hpp"
#include "eval/planner_attacker.hpp"
#include "plan/formation.hpp"

namespace sslkit::eval {
namespace {

BatchOptions full_options(const std::string& policies, std::uint32_t kicks) {
  BatchOptions o;
  o.opponents = {"builtin:zonal"};
  o.kicks = kicks;
  o.policies = policies;
  o.seed = 21;
  o.progress = false;
  return o;  // fast = false: the full chain is the default
}

TEST(EvalFullChain, IsTheDefaultModeAndRecordedInTheConfig) {
  BatchOptions o = full_options("primitive", 1);
  BatchConfig cfg = make_batch_config(o);
  EXPECT_EQ(cfg.mode, "full");
  EXPECT_EQ(cfg.to_json()["mode"], "full");
  EXPECT_EQ(cfg.extra["full_chain"]["cameras"], 4);  // the 2017 field: 4 cameras
  EXPECT_EQ(cfg.extra["full_chain"]["radio"], "codec v1");
  o.fast = true;
  EXPECT_EQ(make_batch_config(o).mode, "fast");
  EXPECT_FALSE(make_batch_config(o).extra.contains("full_chain"));
  EXPECT_EQ(default_camera_count(RuleSet::division_a().field), 8);
  EXPECT_EQ(default_camera_count(RuleSet::division_b().field), 4);
}

TEST(EvalFullChain, EveryStageRunsAndTheReportIsDeterministic) {
  BatchOptions o = full_options("primitive,planner", 3);
  o.threads = 1;
  ChainProfile prof;
  Report one = run_evaluation(o, &prof);
  // 6 kicks, each through the cameras (4 x 75 Hz for several seconds), fusion, policy, radio.
  EXPECT_EQ(prof.kicks, 6u);
  EXPECT_GT(prof.frames, 6u * 4 * 75 * 2);
  EXPECT_GT(prof.decisions, 6u * 60 * 2);
  EXPECT_GT(prof.camera, 0.0);
  EXPECT_GT(prof.fusion, 0.0);
  EXPECT_GT(prof.planner, 0.0);
  EXPECT_GT(prof.radio, 0.0);
  ASSERT_EQ(one.cells.size(), 2u);
  for (const auto& c : one.cells) EXPECT_EQ(c.kicks.size(), 3u);
  const std::string a = report_json_text(one);
  o.threads = 2;
  EXPECT_EQ(a, report_json_text(run_evaluation(o))) << "thread count changed the report";
  // Shards merge into the same bytes.
  std::vector<Report> parts;
  for (const char* s : {"1/2", "2/2"}) {
    o.shard = s;
    o.threads = 1;
    parts.push_back(report_from_json(nlohmann::json::parse(report_json_text(run_evaluation(o))), s));
  }
  EXPECT_EQ(report_json_text(merge_reports(parts, {"a", "b"})), a) << "shards merged differ from the whole";
}

TEST(EvalFullChain, MergeRefusesToMixModes) {
  BatchOptions o = full_options("primitive", 4);
  o.threads = 2;
  o.shard = "1/2";
  Report full = run_evaluation(o);
  o.fast = true;
  o.shard = "2/2";
  Report fast = run_evaluation(o);
  EXPECT_THROW(merge_reports({full, fast}, {"full", "fast"}), DataError);
}

TEST(EvalFullChain, PlannerNeedsItsFactory) {
  BatchOptions o = full_options("planner", 1);
  BatchConfig cfg = make_batch_config(o);
  EXPECT_THROW(make_full_chain_attackers(cfg, {}), UsageError);
}

// --- --initial-action / planner+initial ------------------------------------------------

std::string write_file(const std::string& name, const std::string& text) {
  auto p = std::filesystem::temp_directory_path() / ("sslkit-fullchain-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(EvalInitialAction, OptionsAreCheckedAndRecorded) {
  const std::string lob = write_file("lob.json", R"({"name": "zonal", "initial_action": {"type": "lob"}})");
  const std::string other = write_file("other.json", R"({"name": "erforce-like", "initial_action": {"type": "pass", "role": "far-post"}})");
  const std::string bad = write_file("bad.json", R"({"name": "zonal", "initial_action": {"type": "teleport"}})");
  BatchOptions o = full_options("planner", 1);
  o.fast = true;
  o.opponents = {"builtin:zonal", "builtin:wall-heavy"};
  o.policies = "planner,planner+initial";
  EXPECT_THROW(make_batch_config(o), UsageError);  // planner+initial without a file
  o.policies = "planner";
  o.initial_actions = {lob};
  BatchConfig c = make_batch_config(o);
  ASSERT_EQ(c.policies.size(), 2u);  // added
  EXPECT_EQ(c.policies[1].name(), "planner+initial");
  EXPECT_EQ(c.policies[1].seed_name(), "planner");
  EXPECT_EQ(c.extra["initial_actions"], nlohmann::json::parse(R"({"zonal": {"type": "lob"}})"));
  EXPECT_EQ(c.to_json()["extra"]["initial_actions"]["zonal"]["type"], "lob");
  o.initial_actions = {other};  // its name is no opponent model here
  EXPECT_THROW(make_batch_config(o), UsageError);
  o.initial_actions = {"wall-heavy=" + other};
  c = make_batch_config(o);
  EXPECT_EQ(c.extra["initial_actions"], nlohmann::json::parse(R"({"wall-heavy": {"type": "pass", "role": "far-post"}})"));
  o.initial_actions = {"*=" + other, lob};  // zonal its own, the rest from *
  c = make_batch_config(o);
  EXPECT_EQ(c.extra["initial_actions"]["zonal"]["type"], "lob");
  EXPECT_EQ(c.extra["initial_actions"]["wall-heavy"]["type"], "pass");
  o.initial_actions = {"nobody=" + lob};
  EXPECT_THROW(make_batch_config(o), UsageError);
  o.initial_actions = {lob, "zonal=" + lob};
  EXPECT_THROW(make_batch_config(o), UsageError);
  o.initial_actions = {bad};
  EXPECT_THROW(make_batch_config(o), DataError);
  o.initial_actions = {"/nonexistent/sslkit.json"};
  EXPECT_THROW(make_batch_config(o), Error);
  for (const auto& f : {lob, other, bad}) std::remove(f.c_str());
}

// The first kick of ours in each kick: chip or flat, and where it went.
struct FirstKick {
  bool kicked = false, chip = false;
  Vec2 pos = Vec2::Zero(), vel = Vec2::Zero();
  bool operator==(const FirstKick& o) const {
    return kicked == o.kicked && chip == o.chip && pos == o.pos && vel == o.vel;
  }
};

std::vector<FirstKick> first_kicks(const BatchConfig& cfg, bool full_chain) {
  // The runner's own kick simulator, with an observer (the same hook the full chain uses)
  // watching our first kick.
  auto kicks = std::make_shared<std::vector<FirstKick>>(cfg.kicks * cfg.policies.size());
  KickSimSettings s;
  AttackerRunFactory inner;
  if (full_chain) {
    inner = make_full_chain_attackers(cfg, make_planner_factory(cfg, ""));
  } else {
    AttackerFactory a = make_planner_attackers(cfg, "");
    inner = [a](const KickSetup& k, const sim::World& w) { return AttackerRun{a(k, w), {}}; };
  }
  const std::size_t kicks_per = cfg.kicks;
  s.attacker_run = [inner, kicks, kicks_per](const KickSetup& k, const sim::World& w) {
    AttackerRun run = inner(k, w);
    FirstKick* fk = &(*kicks)[k.policy_index * kicks_per + k.index];
    auto observe = run.observe;
    run.observe = [fk, observe](const sim::World& world) {
      if (observe) observe(world);
      for (const auto& e : world.events())
        if (!fk->kicked && e.type == sim::EventType::kKick && e.team == sim::TeamColor::kBlue) {
          fk->kicked = true;
          fk->chip = e.chip;
          fk->pos = e.pos.head<2>();
          fk->vel = e.vel.head<2>();
        }
    };
    return run;
  };
  run_batch(cfg, make_kick_simulator(cfg, s), {2, {}, false});
  return *kicks;
}

TEST(EvalInitialAction, ForcesTheFirstActionDeterministically) {
  const std::string lob = write_file("lob2.json", R"({"name": "wall-heavy", "initial_action": {"type": "lob"}})");
  BatchOptions o = full_options("planner", 4);
  o.opponents = {"builtin:wall-heavy"};
  o.fast = true;
  o.initial_actions = {lob};
  BatchConfig cfg = make_batch_config(o);
  ASSERT_EQ(cfg.policies.size(), 2u);
  std::vector<FirstKick> a = first_kicks(cfg, false);
  ASSERT_EQ(a.size(), 8u);
  int planner_flat = 0;
  for (std::uint32_t i = 0; i < 4; ++i) {
    const FirstKick& plain = a[i];
    const FirstKick& forced = a[4 + i];
    ASSERT_TRUE(forced.kicked) << "kick " << i;
    EXPECT_TRUE(forced.chip) << "kick " << i << ": the file says lob, the first kick was flat";
    planner_flat += plain.kicked && !plain.chip;
  }
  EXPECT_GT(planner_flat, 0) << "the planner alone chips anyway: the test shows nothing";
  EXPECT_EQ(a, first_kicks(cfg, false)) << "not deterministic";
  // Through the full chain too.
  o.fast = false;
  o.kicks = 2;
  cfg = make_batch_config(o);
  std::vector<FirstKick> f = first_kicks(cfg, true);
  for (std::uint32_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(f[2 + i].kicked) << "full chain kick " << i;
    EXPECT_TRUE(f[2 + i].chip) << "full chain kick " << i;
  }
  std::remove(lob.c_str());
}

// planner+initial reads a file's formation_routines (through the batch configuration into the
// planner): the routine listed for the set-up the kick starts against, the zone's list for any other.
TEST(EvalInitialAction, FormationRoutinesPickTheRoutineForTheSetUpInFront) {
  BatchOptions o = full_options("planner", 1);
  o.fast = true;
  o.opponents = {"builtin:wall-heavy"};
  const BatchConfig probe = make_batch_config(o);
  const KickSetup k = kick_setup(probe, 0, 0, 0);
  const std::string zone = plan::zone_name(plan::classify_zone(k.restart, probe.rules.field));
  const std::string key = plan::observe_formation(kick_scene(probe, k), probe.rules.field).key();
  auto first_routine = [&](const std::string& formation) {
    const nlohmann::json f = {{"name", "wall-heavy"},
                              {"zone_routines", {{zone, {"corner-short"}}}},
                              {"formation_routines", {{zone, {{formation, {"side-direct-shot"}}}}}}};
    const std::string path = write_file("formation.json", f.dump()), trace = path + ".trace";
    BatchOptions b = o;
    b.policies = "planner+initial";
    b.initial_actions = {path};
    kick_trace_open(trace);
    run_evaluation(b);
    kick_trace_commit();
    std::ifstream in(trace);
    std::string line, routine;
    while (routine.empty() && std::getline(in, line)) {
      const nlohmann::json j = nlohmann::json::parse(line);
      if (j["kind"] == "plan") routine = j["r"].get<std::string>();
    }
    std::remove(path.c_str());
    std::remove(trace.c_str());
    return routine;
  };
  EXPECT_EQ(first_routine(key), "side-direct-shot") << zone << " " << key;
  EXPECT_EQ(first_routine("b9-m9-w9"), "corner-short");
}

TEST(EvalInitialAction, WithoutAnActionForTheOpponentItPlaysAsThePlanner) {
  const std::string lob = write_file("lob3.json", R"({"name": "zonal", "initial_action": {"type": "lob"}})");
  BatchOptions o = full_options("planner", 3);
  o.fast = true;
  o.opponents = {"builtin:zonal", "builtin:deep-goalie"};
  o.initial_actions = {lob};
  Report r = run_evaluation(o);
  // deep-goalie has no initial action: its two rows are the same kicks (shared kick
  // seed), outcome for outcome.
  const Cell* plain = r.find("deep-goalie", "planner");
  const Cell* forced = r.find("deep-goalie", "planner+initial");
  ASSERT_TRUE(plain && forced);
  ASSERT_EQ(plain->kicks.size(), forced->kicks.size());
  for (std::size_t i = 0; i < plain->kicks.size(); ++i) EXPECT_EQ(plain->kicks[i].outcome, forced->kicks[i].outcome);
  std::remove(lob.c_str());
}

}  // namespace
}  // namespace sslkit::eval
