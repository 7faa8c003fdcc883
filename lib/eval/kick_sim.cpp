#include "eval/kick_sim.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "eval/defense_model.hpp"
#include "io/bytes.hpp"
#include "eval/model_defender.hpp"

namespace sslkit::eval {

KickResult classify(sim::Outcome o, const KickTrace& tr) {
  KickResult r;
  if (tr.shot) r.shot_origin = tr.shot_origin;
  if (tr.too_fast) {
    r.outcome = Outcome::kRuleViolation;
    return r;
  }
  switch (o) {
    case sim::Outcome::kGoal: r.outcome = Outcome::kGoal; break;
    case sim::Outcome::kInvalidGoal:
    case sim::Outcome::kDoubleTouch: r.outcome = Outcome::kRuleViolation; break;
    case sim::Outcome::kBallOut:
      r.outcome = tr.shot && tr.since_shot_defender_touch ? Outcome::kSaved : Outcome::kOut;
      break;
    case sim::Outcome::kPossessionLost:
    case sim::Outcome::kOwnGoal:  // the defence scored in our goal: it had won the ball
      r.outcome = tr.shot ? Outcome::kSaved : Outcome::kIntercepted;
      break;
    case sim::Outcome::kNone:
    case sim::Outcome::kTimeout:
    case sim::Outcome::kPlacementFailed: r.outcome = Outcome::kTimeout; break;
  }
  return r;
}

void trace_step(const sim::World& w, double max_ball_speed, KickTrace& tr) {
  const Field& f = w.field();
  for (const auto& e : w.events()) {
    if (e.team != sim::TeamColor::kBlue) {
      if (e.type == sim::EventType::kTouch || e.type == sim::EventType::kCapture || e.type == sim::EventType::kKick)
        if (tr.shot) tr.since_shot_defender_touch = true;
      continue;
    }
    if (e.type == sim::EventType::kCapture || e.type == sim::EventType::kTouch) {
      // Our robot has the ball again: a later loss is not a save of that shot.
      if (tr.shot && e.type == sim::EventType::kCapture) tr.shot = false, tr.since_shot_defender_touch = false;
      continue;
    }
    if (e.type != sim::EventType::kKick) continue;
    if (e.vel.norm() > max_ball_speed + 0.01) tr.too_fast = true;
    Vec2 v = e.vel.head<2>();
    Vec2 p = e.pos.head<2>();
    bool shot = false;
    if (v.x() > 1e-3) {
      double s = (f.half_length() - p.x()) / v.x();
      double y = p.y() + v.y() * s;
      shot = std::abs(y) <= f.goal_width / 2 + 0.05;
    }
    tr.shot = shot;
    tr.since_shot_defender_touch = false;
    if (shot) tr.shot_origin = p;
  }
}

sim::Controller primitive_attacker() { return sim::make_attacker(); }

namespace {
std::mutex g_trace_mu;
std::unique_ptr<ByteSink> g_trace_sink;  // --trace FILE
std::FILE* trace_file() {
  static std::FILE* f = [] {
    const char* p = std::getenv("SSLKIT_KICK_TRACE");
    return p && *p ? std::fopen(p, "a") : nullptr;
  }();
  return f;
}

double r4(double v) { return std::round(v * 1e4) / 1e4; }

// Every robot: [team (0 blue, 1 yellow), id, x, y, vx, vy, orientation].
nlohmann::json robots_json(const sim::World& w) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : w.robots())
    if (r.present)
      a.push_back({r.team == sim::TeamColor::kBlue ? 0 : 1, r.id, r4(r.pos.x()), r4(r.pos.y()), r4(r.vel.x()),
                   r4(r.vel.y()), r4(r.orientation)});
  return a;
}

// The ball events of one step (kicks, touches, captures, releases, goal, out).
void trace_events(const sim::World& w, const sim::RefereeModel& ref, nlohmann::json& ev) {
  for (const auto& e : w.events()) {
    using sim::EventType;
    if (e.type == EventType::kRobotCollision || e.type == EventType::kWallBounce) continue;
    // A resting contact fires a touch every step: only the first of a run by the same robot.
    if (e.type == EventType::kTouch && !ev.empty() && ev.back()["e"] == "touch" &&
        ev.back()["team"] == (e.team == sim::TeamColor::kBlue ? 0 : 1) &&
        ev.back()["id"] == (e.robot >= 0 ? static_cast<int>(e.robot_id) : -1))
      continue;
    nlohmann::json j{{"e", sim::event_name(e.type)},
                     {"t", r4(e.t)},
                     {"team", e.team == sim::TeamColor::kBlue ? 0 : 1},
                     {"id", e.robot >= 0 ? static_cast<int>(e.robot_id) : -1},
                     {"p", {r4(e.pos.x()), r4(e.pos.y()), r4(e.pos.z())}},
                     {"v", {r4(e.vel.x()), r4(e.vel.y()), r4(e.vel.z())}}};
    if (e.type == EventType::kKick) j["chip"] = e.chip;
    if (e.type == EventType::kKick || e.type == EventType::kCapture) j["robots"] = robots_json(w);
    if (ref.ball_in_play()) j["play"] = r4(ref.in_play_time());
    ev.push_back(std::move(j));
  }
}
}  // namespace

bool kick_trace_enabled() { return g_trace_sink != nullptr || trace_file() != nullptr; }

void kick_trace_write(const std::string& line) {
  if (g_trace_sink) {
    std::lock_guard<std::mutex> lk(g_trace_mu);
    g_trace_sink->write(line.data(), line.size());
    g_trace_sink->write("\n", 1);
    return;
  }
  std::FILE* f = trace_file();
  if (!f) return;
  std::lock_guard<std::mutex> lk(g_trace_mu);
  std::fputs(line.c_str(), f);
  std::fputc('\n', f);
  std::fflush(f);
}

void kick_trace_open(const std::string& path) { g_trace_sink = open_output_file(path); }

void kick_trace_commit() {
  if (!g_trace_sink) return;
  g_trace_sink->commit();
  g_trace_sink.reset();
}

namespace {

// The episode of one kick, set up but not started: both teams placed by lib/sim's free-kick
// set-up (scene seed: the same for every policy), the defenders on their model's slots, the
// ball at the restart. `attacker` plays our team.
std::unique_ptr<sim::Episode> set_up_kick(const BatchConfig& cfg, const KickSimSettings& s, const KickSetup& k,
                                          sim::Controller attacker) {
  const DefenseModel& model = defense_model_of(*k.opponent);
  sim::EpisodeConfig ec;
  ec.world.rules = cfg.rules;
  ec.world.robot_yellow = defender_spec(model);
  ec.world.cap_kick_to_rules = false;  // exceeding the limit must show as a violation
  ec.referee.rules = cfg.rules;
  ec.referee.kicking_team = sim::TeamColor::kBlue;
  ec.referee.blue_on_positive_half = false;  // blue attacks +x: the attack frame is the field frame
  ec.referee.stop_duration = s.stop_duration;
  ec.referee.episode_timeout = cfg.rules.free_kick_time + s.play_time;
  ec.referee.blue_name = "sslkit";
  ec.referee.yellow_name = model.name;
  ec.control_period = s.control_period;
  ec.max_duration = s.stop_duration + ec.referee.episode_timeout + 1.0;
  Rng scene(k.scene_seed);
  const std::uint64_t defence_seed = scene.next();
  auto run = std::make_unique<sim::Episode>(ec, std::move(attacker), make_model_defender(k.opponent->model, defence_seed));
  sim::FreeKickSetup fs;
  fs.kicking = sim::TeamColor::kBlue;
  fs.ball = k.restart;
  fs.attackers = cfg.rules.robots_per_team;
  fs.defenders = cfg.rules.robots_per_team;
  sim::setup_free_kick(run->world(), run->referee(), fs, scene);
  place_defenders(run->world(), run->referee(), sim::TeamColor::kYellow, k.opponent->model, defence_seed);
  return run;
}

class PhysicsKick : public KickSimulator {
 public:
  PhysicsKick(const BatchConfig& cfg, const KickSimSettings& s) : cfg_(cfg), s_(s) {}

  KickResult play(const KickSetup& k) override {
    auto attacker = std::make_shared<sim::Controller>();
    std::unique_ptr<sim::Episode> episode = set_up_kick(cfg_, s_, k, [attacker](const sim::World& w, const sim::RefereeModel& r, sim::TeamColor t, sim::TeamCommands& c) {
      (*attacker)(w, r, t, c);
    });
    sim::Episode& run = *episode;
    std::function<void(const sim::World&)> observe;
    if (s_.attacker_run) {
      AttackerRun a = s_.attacker_run(k, run.world());
      *attacker = std::move(a.control);
      observe = std::move(a.observe);
    } else if (s_.attacker) {
      *attacker = s_.attacker(k, run.world());
    } else if (k.policy->kind == Policy::Kind::kPrimitive) {
      *attacker = primitive_attacker();
    } else {
      throw UsageError("policy '" + k.policy->name() +
                       "' needs the planner controller from lib/plan, which this build does not have yet");
    }
    KickTrace trace;
    const double cap = cfg_.rules.max_ball_speed;
    const bool diag = kick_trace_enabled();
    nlohmann::json events = nlohmann::json::array();
    run.on_step = [&](const sim::World& w, const sim::RefereeModel& ref) {
      if (observe) observe(w);
      trace_step(w, cap, trace);
      if (diag) trace_events(w, ref, events);
    };
    sim::EpisodeResult res = run.run();
    KickResult out = classify(res.outcome, trace);
    if (diag)
      kick_trace_write(nlohmann::json{{"kind", "kick"},
                                      {"o", k.opponent->name},
                                      {"pol", k.policy->name()},
                                      {"i", k.index},
                                      {"outcome", std::string(outcome_name(out.outcome))},
                                      {"ev", std::move(events)}}
                           .dump());
    return out;
  }

 private:
  const BatchConfig& cfg_;
  KickSimSettings s_;
};

}  // namespace

plan::FkState kick_scene(const BatchConfig& cfg, const KickSetup& k) {
  std::unique_ptr<sim::Episode> run = set_up_kick(cfg, KickSimSettings{}, k, {});
  const sim::World& w = run->world();
  plan::FkState s;
  s.ball = w.ball().pos.head<2>();
  for (const auto& r : w.robots()) {
    if (!r.present) continue;
    const bool ours = r.team == sim::TeamColor::kBlue;
    int& n = ours ? s.n_ours : s.n_theirs;
    if (n >= plan::kMaxRobots) continue;
    plan::Robot& x = (ours ? s.ours : s.theirs)[static_cast<std::size_t>(n++)];
    x.pos = r.pos, x.vel = r.vel, x.theta = r.orientation, x.id = r.id;
  }
  return s;
}

SimulatorFactory make_kick_simulator(const BatchConfig& config, KickSimSettings settings) {
  if (settings.full_chain && !settings.attacker_run)
    throw UsageError("the full chain (camera model -> fusion -> planner -> radio codec -> physics) is not "
                     "wired in this build yet; use --fast");
  return [&config, settings] { return std::make_unique<PhysicsKick>(config, settings); };
}

}  // namespace sslkit::eval
