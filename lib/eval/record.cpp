#include "eval/record.hpp"

#include <algorithm>
#include <memory>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "eval/kick_sim.hpp"
#include "eval/model_defender.hpp"
#include "io/log_file.hpp"
#include "sim/camera.hpp"
#include "sim/episode.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"

namespace sslkit::eval {

RecordSummary record_free_kicks(const DefenseModel& model, const std::string& path, const RecordOptions& opt) {
  auto rules = RuleSet::named(opt.rules);
  if (!rules) throw UsageError("unknown rule set '" + opt.rules + "'");
  auto shared = std::make_shared<const DefenseModel>(model);
  RestartDistribution restarts = RestartDistribution::default_mix(*rules);
  LogWriter log(path);
  RecordSummary sum;
  double t0 = opt.start_time;
  for (int k = 0; k < opt.kicks; ++k) {
    Rng rng = Rng::derive(opt.seed, static_cast<std::uint64_t>(k));
    sim::EpisodeConfig ec;
    ec.world.rules = *rules;
    ec.world.robot_yellow = defender_spec(model);
    ec.world.start_time = t0;
    ec.referee.rules = *rules;
    ec.referee.kicking_team = sim::TeamColor::kBlue;
    ec.referee.blue_on_positive_half = (k % 2) == 1;  // both field sides, as in a real game
    ec.referee.blue_name = "sslkit";
    ec.referee.yellow_name = model.name;
    ec.referee.episode_timeout = rules->free_kick_time + 4.0;
    std::uint64_t dseed = rng.next();
    sim::Episode ep(ec, primitive_attacker(), make_model_defender(shared, dseed));
    auto sample = restarts.sample(rules->field, rng);
    sim::FreeKickSetup fs;
    fs.kicking = sim::TeamColor::kBlue;
    // The sampler works in the attack frame (+x); mirror when blue attacks -x.
    const double attack = -static_cast<double>(ep.referee().own_goal_side(sim::TeamColor::kBlue));
    fs.ball = attack * sample.pos;
    fs.attackers = fs.defenders = rules->robots_per_team;
    sim::setup_free_kick(ep.world(), ep.referee(), fs, rng);
    place_defenders(ep.world(), ep.referee(), sim::TeamColor::kYellow, shared, dseed);

    sim::CameraConfig cc;
    cc.count = opt.cameras;
    sim::CameraRig rig(rules->field, cc, rng.next(), t0);
    std::vector<sim::CameraFrame> frames;
    bool geometry_sent = false;
    ep.on_step = [&](const sim::World& w, const sim::RefereeModel&) {
      sim::RefereeModel& ref = ep.referee();
      if (!geometry_sent) {
        SSL_WrapperPacket g;
        rig.geometry(w.config().ball, g.mutable_geometry());
        log.write(static_cast<std::int64_t>(w.time() * 1e9), static_cast<int>(LogType::kVision2014), g.SerializeAsString());
        geometry_sent = true;
      }
      Referee msg;
      if (ref.poll(w.time(), &msg)) {
        log.write(static_cast<std::int64_t>(w.time() * 1e9), static_cast<int>(LogType::kRefbox2013), msg.SerializeAsString());
        ++sum.referee_messages;
      }
      frames.clear();
      rig.capture(w, frames);
      std::sort(frames.begin(), frames.end(), [](const auto& a, const auto& b) { return a.t_receive < b.t_receive; });
      for (const auto& f : frames) {
        log.write(static_cast<std::int64_t>(f.t_receive * 1e9), static_cast<int>(LogType::kVision2014), f.bytes);
        ++sum.vision_frames;
      }
    };
    ep.run();
    // A final STOP closes the free-kick window for the cutter.
    Referee stop;
    ep.referee().fill(ep.world().time(), &stop);
    stop.set_command(Referee::STOP);
    stop.set_command_counter(stop.command_counter() + 1);
    log.write(static_cast<std::int64_t>(ep.world().time() * 1e9), static_cast<int>(LogType::kRefbox2013), stop.SerializeAsString());
    ++sum.kicks;
    t0 = ep.world().time() + 2.0;
  }
  log.commit();
  return sum;
}

}  // namespace sslkit::eval
