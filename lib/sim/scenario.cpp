#include "sim/scenario.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cmath>
#include <memory>

#include "core/error.hpp"
#include "core/time.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "sslkit.pb.h"

namespace sslkit::sim {

namespace {

struct Def {
  const char* name;
  const char* help;
  double duration;  // [s] default length
};

const Def kDefs[] = {
    {"static", "robots and ball at rest (noise, misses, ghosts only)", 5.0},
    {"moving", "robots driving and turning between random waypoints, a rolling ball", 10.0},
    {"flat-kicks", "one robot kicks the ball flat at 2-6.5 m/s to random points, again and again", 15.0},
    {"chips", "one robot chips the ball (30-50 deg, 3-6.5 m/s), again and again", 15.0},
    {"passes", "two robots pass to each other, receive with the dribbler, turn and pass back", 15.0},
    {"camera-seams", "ball and robots crossing and running along the camera boundaries", 12.0},
    {"free-kick", "a full free kick: STOP, optional placement, DIRECT_FREE, play to the end", 25.0},
};

const Def* find_def(std::string_view name) {
  for (const Def& d : kDefs)
    if (name == d.name) return &d;
  return nullptr;
}

// Random point inside the field lines, `margin` [m] from them.
Vec2 random_point(const Field& f, Rng& rng, double margin) {
  return {rng.uniform(-f.half_length() + margin, f.half_length() - margin),
          rng.uniform(-f.half_width() + margin, f.half_width() - margin)};
}

// A robot that kicks the ball to random aims, fetching it after each kick.
struct KickerScript {
  Rng rng;
  double min_speed, max_speed, min_elev, max_elev;
  bool along_seams = false;
  Vec2 aim = Vec2::Zero();
  double speed = 0, elev = 0;
  bool armed = false;
};

Controller kicker_controller(std::shared_ptr<KickerScript> s) {
  return [s](const World& w, const RefereeModel&, TeamColor team, TeamCommands& out) {
    int k = w.find(team, 0);
    if (k < 0) return;
    const SimRobot& r = w.robot(k);
    const SimBall& b = w.ball();
    bool moving = b.vel.norm() > 0.05 && b.held_by < 0;
    if (moving && s->armed && b.vel.norm() > 0.8) s->armed = false;  // the kick happened
    if (moving) {
      out.set(r.id, move_to(r, r.pos, r.orientation));
      return;
    }
    const Field& f = w.field();
    if (!s->armed) {
      s->armed = true;
      s->speed = s->rng.uniform(s->min_speed, s->max_speed);
      s->elev = s->rng.uniform(s->min_elev, s->max_elev);
      if (s->along_seams) {
        // Along or across a camera boundary: x = 0 (all layouts) or y = 0 (2 rows).
        bool along_y0 = s->rng.chance(0.5);
        s->aim = along_y0 ? Vec2(b.pos.x() > 0 ? -f.half_length() + 1 : f.half_length() - 1, 0.02)
                          : Vec2(b.pos.x() > 0 ? -1.5 : 1.5, s->rng.uniform(-1, 1));
      } else {
        s->aim = random_point(f, s->rng, 1.0);
      }
    }
    out.set(r.id, kick_towards(r, b.pos.head<2>(), s->aim, s->speed, s->elev));
  };
}

// Robots driving between random waypoints.
struct WanderScript {
  Rng rng;
  std::array<Vec2, kMaxRobotsPerTeam> goal{};
  std::array<double, kMaxRobotsPerTeam> heading{};
  std::array<bool, kMaxRobotsPerTeam> has{};
  bool seams = false;
  int skip_id = -1;  // a robot scripted by someone else
};

Controller wander_controller(std::shared_ptr<WanderScript> s) {
  return [s](const World& w, const RefereeModel&, TeamColor team, TeamCommands& out) {
    const Field& f = w.field();
    for (const SimRobot& r : w.robots()) {
      if (!r.present || r.team != team || static_cast<int>(r.id) == s->skip_id) continue;
      if (!s->has[r.id] || (r.pos - s->goal[r.id]).norm() < 0.05) {
        s->has[r.id] = true;
        if (s->seams) {
          // Back and forth across the x = 0 seam at a fixed y.
          s->goal[r.id] = Vec2(r.pos.x() > 0 ? -1.2 : 1.2, r.pos.y());
        } else {
          s->goal[r.id] = random_point(f, s->rng, 0.3);
        }
        s->heading[r.id] = s->rng.uniform(-kPi, kPi);
      }
      out.set(r.id, move_to(r, s->goal[r.id], s->heading[r.id]));
    }
  };
}

// Two robots passing: the holder turns to its mate and passes, the mate receives.
struct PassScript {
  Rng rng;
};

Controller pass_controller(std::shared_ptr<PassScript> s) {
  return [s](const World& w, const RefereeModel&, TeamColor team, TeamCommands& out) {
    int a = w.find(team, 0), c = w.find(team, 1);
    if (a < 0 || c < 0) return;
    const SimBall& b = w.ball();
    const Vec2 bp = b.pos.head<2>();
    bool moving = b.held_by < 0 && b.vel.head<2>().norm() > 0.3;
    for (int me : {a, c}) {
      const SimRobot& r = w.robot(me);
      const SimRobot& mate = w.robot(me == a ? c : a);
      double to_mate = angle_of(mate.pos - r.pos);
      if (b.held_by == me) {
        SimCommand cmd = move_to(r, r.pos, to_mate);
        cmd.dribbler = 1.0;
        if (std::abs(wrap_angle(to_mate - r.orientation)) < 0.03) {
          cmd.kick_speed = s->rng.uniform(2.5, 4.5);
          cmd.dribbler = 0;
        }
        out.set(r.id, cmd);
      } else if (moving && (bp - r.pos).dot(b.vel.head<2>()) < 0) {
        // The ball comes towards me: get on its path, face it, dribbler on.
        Vec2 dir = b.vel.head<2>().normalized();
        Vec2 on_path = bp + dir * std::max(0.0, (r.pos - bp).dot(dir));
        SimCommand cmd = move_to(r, on_path, angle_of(-dir));
        cmd.dribbler = 1.0;
        out.set(r.id, cmd);
      } else if (!moving && b.held_by < 0 &&
                 (bp - r.pos).squaredNorm() <= (bp - mate.pos).squaredNorm()) {
        // Loose ball nearer to me: go and get it.
        SimCommand cmd = move_to(r, bp - (bp - r.pos).normalized() * 0.05, angle_of(bp - r.pos), 1.0);
        cmd.dribbler = 1.0;
        out.set(r.id, cmd);
      } else {
        out.set(r.id, move_to(r, r.pos, angle_of(bp - r.pos)));
      }
    }
  };
}

// Ordered output of log records.
struct Pending {
  std::int64_t t_ns;
  std::uint64_t seq;
  int type;
  std::string payload;
};

}  // namespace

const std::vector<std::string>& scenario_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Def& d : kDefs) n.push_back(d.name);
    return n;
  }();
  return names;
}

std::string scenario_help() {
  std::string s;
  for (const Def& d : kDefs) s += std::string("  ") + d.name + ": " + d.help + "\n";
  return s;
}

std::vector<ScenarioSummary> generate(const GenerateOptions& opt, const ScenarioSink& sink) {
  auto rules = RuleSet::named(opt.rules);
  if (!rules) throw UsageError("unknown rule set '" + opt.rules + "' (use 2017, div-a or div-b)");
  for (const std::string& s : opt.scenarios)
    if (!find_def(s)) throw UsageError("unknown scenario '" + s + "'", "known: " + [] {
                               std::string k;
                               for (const Def& d : kDefs) k += (k.empty() ? "" : ", ") + std::string(d.name);
                               return k;
                             }());
  std::vector<ScenarioSummary> summaries;
  // World time starts at 0 in every scenario; timestamps are epoch + world time, with the
  // epoch in integer ns so the Unix times in the log do not lose precision.
  std::int64_t epoch_ns = s_to_ns(opt.start_time);
  std::uint64_t truth_seq = 0;
  for (std::size_t si = 0; si < opt.scenarios.size(); ++si) {
    const Def& def = *find_def(opt.scenarios[si]);
    const std::string name = def.name;
    const double duration = opt.duration > 0 ? opt.duration : def.duration;
    Rng rng = Rng::derive(opt.seed, si * 16 + 1);
    EpisodeConfig cfg;
    cfg.world.rules = *rules;
    cfg.world.dt = opt.dt;
    cfg.world.start_time = 0;
    cfg.referee.epoch_ns = epoch_ns;
    const double t0 = 0;
    cfg.referee.rules = *rules;
    cfg.referee.stop_duration = 1.0;
    cfg.referee.blue_on_positive_half = rng.chance(0.5);
    cfg.max_duration = duration + 1.0;
    const Field& field = rules->field;
    int n = opt.robots_per_team > 0 ? opt.robots_per_team : rules->robots_per_team;
    n = std::clamp(n, 1, kMaxRobotsPerTeam);
    Controller blue, yellow;
    bool free_kick = name == "free-kick";
    FreeKickSetup setup;
    setup.attackers = setup.defenders = n;
    if (free_kick) {
      setup.kicking = rng.chance(0.5) ? TeamColor::kBlue : TeamColor::kYellow;
      cfg.referee.kicking_team = setup.kicking;
      cfg.referee.episode_timeout = std::max(1.0, duration - 5.0);
      // The ball in the kickers' attacking half.
      int attack_side = (setup.kicking == TeamColor::kBlue) == cfg.referee.blue_on_positive_half ? -1 : 1;
      setup.ball = Vec2(attack_side * rng.uniform(0.5, field.half_length() - 1.5),
                        rng.uniform(-field.half_width() + 0.5, field.half_width() - 0.5));
      if (rng.chance(0.5)) {
        cfg.referee.placement = true;
        cfg.referee.placement_target =
            setup.ball + Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)) * 0.8;
        cfg.referee.placement_target.x() =
            std::clamp(cfg.referee.placement_target.x(), -field.half_length() + 1.5, field.half_length() - 1.5);
        cfg.referee.placement_target.y() =
            std::clamp(cfg.referee.placement_target.y(), -field.half_width() + 0.3, field.half_width() - 0.3);
      }
      Controller att = make_attacker(), def_ctrl = make_defender();
      blue = setup.kicking == TeamColor::kBlue ? att : def_ctrl;
      yellow = setup.kicking == TeamColor::kBlue ? def_ctrl : att;
    } else {
      cfg.referee.force_start = true;
      setup.attackers = setup.defenders = std::min(n, 6);
      setup.ball = random_point(field, rng, 1.0);
      setup.jitter = 0.8;
      if (name == "moving" || name == "camera-seams") {
        auto ws = std::make_shared<WanderScript>(WanderScript{Rng::derive(opt.seed, si * 16 + 2), {}, {}, {}, name == "camera-seams", -1});
        auto wy = std::make_shared<WanderScript>(WanderScript{Rng::derive(opt.seed, si * 16 + 3), {}, {}, {}, name == "camera-seams", -1});
        if (name == "camera-seams") {
          ws->skip_id = 0;
          auto ks = std::make_shared<KickerScript>(KickerScript{Rng::derive(opt.seed, si * 16 + 4), 2.0, 5.0, 0, 0, true});
          Controller kick = kicker_controller(ks), wander = wander_controller(ws);
          blue = [kick, wander](const World& w, const RefereeModel& r, TeamColor t, TeamCommands& c) {
            wander(w, r, t, c);
            kick(w, r, t, c);
          };
        } else {
          blue = wander_controller(ws);
        }
        yellow = wander_controller(wy);
      } else if (name == "flat-kicks" || name == "chips") {
        bool chip = name == "chips";
        auto ks = std::make_shared<KickerScript>(KickerScript{Rng::derive(opt.seed, si * 16 + 4), chip ? 3.0 : 2.0, 6.5,
                                                              chip ? 0.52 : 0.0, chip ? 0.87 : 0.0, false});
        blue = kicker_controller(ks);
        yellow = make_idle();
        setup.attackers = setup.defenders = std::min(n, 3);
      } else if (name == "passes") {
        blue = pass_controller(std::make_shared<PassScript>(PassScript{Rng::derive(opt.seed, si * 16 + 5)}));
        yellow = make_idle();
        setup.attackers = 2;
        setup.defenders = std::min(n, 3);
      } else {
        blue = make_idle();
        yellow = make_idle();
      }
    }
    Episode ep(cfg, blue, yellow);
    World& w = ep.world();
    setup_free_kick(w, ep.referee(), setup, rng);
    if (name == "passes") {
      w.teleport_robot(w.find(TeamColor::kBlue, 0), {-1.5, 0.3}, 0);
      w.teleport_robot(w.find(TeamColor::kBlue, 1), {1.5, -0.3}, kPi);
      w.teleport_ball({-1.5 + 0.075 + 0.0215 + 0.002, 0.3, 0});
    } else if (name == "moving") {
      w.teleport_ball(Vec3(setup.ball.x(), setup.ball.y(), 0), Vec3(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), 0), true);
    } else if (name == "camera-seams") {
      for (std::uint32_t id = 1; id < 6; ++id) {
        int i = w.find(TeamColor::kBlue, id);
        if (i >= 0) w.teleport_robot(i, {-1.2, -2.0 + 0.8 * id}, 0);
        i = w.find(TeamColor::kYellow, id);
        if (i >= 0) w.teleport_robot(i, {1.2, -1.6 + 0.8 * id}, kPi);
      }
      w.teleport_robot(w.find(TeamColor::kBlue, 0), {-3.0, -0.3}, 0);
      w.teleport_ball({-2.8, 0.02, 0});
    }

    CameraRig rig(field, opt.camera, Rng::derive(opt.seed, si * 16 + 6).next(), t0, epoch_ns);
    ScenarioSummary sum;
    sum.name = name;
    sum.t_start = static_cast<double>(epoch_ns) * 1e-9;
    std::vector<Pending> pending;
    std::vector<CameraFrame> frames;
    std::uint64_t seq = 0;
    auto flush = [&](double upto) {
      std::stable_sort(pending.begin(), pending.end(), [](const Pending& a, const Pending& b) {
        return a.t_ns != b.t_ns ? a.t_ns < b.t_ns : a.seq < b.seq;
      });
      std::size_t k = 0;
      std::int64_t lim = upto > 1e17 ? INT64_MAX : epoch_ns + s_to_ns(upto);
      while (k < pending.size() && pending[k].t_ns <= lim) {
        if (sink.log) sink.log(pending[k].t_ns, pending[k].type, pending[k].payload);
        ++k;
      }
      pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(k));
    };
    auto push_geometry = [&](double t) {
      SSL_WrapperPacket g;
      rig.geometry(cfg.world.ball, g.mutable_geometry());
      pending.push_back({epoch_ns + s_to_ns(t), seq++, 4, g.SerializeAsString()});
    };
    const double t_end = t0 + duration;
    double next_geometry = t0, next_truth = t0;
    double ended_at = -1;
    Referee ref_msg;
    Envelope env;
    while (w.time() < t_end - 1e-9) {
      if (!ep.step()) {
        if (ended_at < 0) ended_at = w.time();
        w.step();  // keep the world going so the log shows what happened next
      }
      const double t = w.time();
      // A ball stuck at the wall or far outside is put back, as a human would.
      if (!free_kick && w.ball().at_rest &&
          (std::abs(w.ball().pos.x()) > field.half_length() - 0.2 || std::abs(w.ball().pos.y()) > field.half_width() - 0.2))
        w.teleport_ball(Vec3(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), 0));
      if (t >= next_geometry) {
        push_geometry(t);
        next_geometry += opt.geometry_period;
      }
      frames.clear();
      rig.capture(w, frames);
      for (CameraFrame& f : frames) {
        pending.push_back({epoch_ns + s_to_ns(f.t_receive), seq++, 4, std::move(f.bytes)});
        ++sum.vision_frames;
      }
      if (ep.referee().poll(t, &ref_msg)) {
        pending.push_back({epoch_ns + s_to_ns(t + 0.0001), seq++, 3, ref_msg.SerializeAsString()});
        ++sum.referee_messages;
      }
      if (opt.truth_rate > 0 && t >= next_truth - 1e-9) {
        next_truth += 1.0 / opt.truth_rate;
        if (sink.truth) {
          env.Clear();
          env.set_t_ns(epoch_ns + s_to_ns(t));
          env.set_source("ssl-evaluate generate");
          env.set_seq(truth_seq);
          w.to_truth(env.mutable_truth(), truth_seq, epoch_ns);
          sink.truth(env);
        }
        ++truth_seq;
        ++sum.truth_samples;
      }
      if (!free_kick || ended_at < 0 || t < ended_at + 1.0) {
        if (pending.size() > 64) flush(t - 0.05);
      } else {
        break;  // free kick over, one second of aftermath logged
      }
    }
    flush(1e300);
    sum.t_end = sum.t_start + w.time();
    sum.outcome = free_kick ? outcome_name(ep.result().outcome) : "none";
    summaries.push_back(sum);
    epoch_ns += s_to_ns(w.time() + opt.gap);
  }
  return summaries;
}

}  // namespace sslkit::sim
