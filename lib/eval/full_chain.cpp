#include "eval/full_chain.hpp"

#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "radio/codec.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "sslkit.pb.h"

namespace sslkit::eval {

void ChainProfile::add(const ChainProfile& o) {
  camera += o.camera;
  fusion += o.fusion;
  planner += o.planner;
  radio += o.radio;
  frames += o.frames;
  decisions += o.decisions;
  kicks += o.kicks;
}

std::string ChainProfile::describe() const {
  const double n = kicks ? static_cast<double>(kicks) : 1.0;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "full chain, %llu kicks, CPU per kick: camera model %.1f ms, fusion %.1f ms, policy %.1f ms, "
                "radio %.2f ms (camera frames %.0f, decisions %.0f per kick)",
                static_cast<unsigned long long>(kicks), camera * 1e3 / n, fusion * 1e3 / n, planner * 1e3 / n,
                radio * 1e3 / n, static_cast<double>(frames) / n, static_cast<double>(decisions) / n);
  return buf;
}

int default_camera_count(const Field& f) { return f.length > 10.0 ? 8 : 4; }

namespace {

constexpr std::uint64_t kCameraStream = 0x43414d4552415321ull;  // "CAMERAS!": camera noise stream of a kick

// CPU time of the calling thread [s]: wall time would count the other threads and
// processes of a loaded machine. A system call (~0.5 us): only taken when profiling.
double thread_cpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::int64_t to_ns(double t) { return static_cast<std::int64_t>(std::llround(t * 1e9)); }

// Everything one kick's chain keeps between physics steps.
class Chain {
 public:
  Chain(const FullChainSettings& s, const Field& field, const sim::World& world, std::uint64_t camera_seed,
        std::unique_ptr<plan::Controller> planner, sim::Controller primitive, std::mutex* profile_mutex,
        ChainProfile* profile)
      : s_(s),
        rig_(field, s.camera, camera_seed),
        vision_(s.vision),
        sender_(s.radio),
        planner_(std::move(planner)),
        primitive_(std::move(primitive)),
        profile_mutex_(profile_mutex),
        profile_(profile) {
    // The geometry packet first, as SSL-Vision sends it: camera calibrations, field, ball model.
    SSL_GeometryData g;
    rig_.geometry(world.config().ball, &g);
    vision_.set_geometry(g);
  }
  Chain(const Chain&) = delete;
  Chain& operator=(const Chain&) = delete;
  ~Chain() {
    if (!profile_) return;
    prof_.kicks = 1;
    std::lock_guard<std::mutex> lock(*profile_mutex_);
    profile_->add(prof_);
  }

  // After every physics step: the cameras that captured in it.
  void observe(const sim::World& w) {
    // Timed only in the steps where a camera captures (the others cost a comparison).
    if (!profile_ || rig_.next_capture() > w.time()) {
      rig_.capture(w, pending_);
      return;
    }
    const double t0 = thread_cpu();
    rig_.capture(w, pending_);
    prof_.camera += thread_cpu() - t0;
  }

  void control(const sim::World& w, const sim::RefereeModel& ref, sim::TeamCommands& out) {
    const double now = w.time();
    const std::int64_t now_ns = to_ns(now);
    if (planner_) {
      if (!fuse(now)) return;  // nothing seen yet: the robots stay as they are
      Referee msg;
      ref.fill(now, &msg);
      const double t0 = cpu();
      auto o = planner_->step(world_, &msg, now);
      prof_.planner += cpu() - t0;
      ++prof_.decisions;
      sender_.update(o.commands, now_ns);
    } else {
      // The primitive routine reads the truth (it has no vision input); its commands
      // still pass the radio, in the robot frame.
      const double t0 = cpu();
      sim::TeamCommands tc;
      primitive_(w, ref, sim::TeamColor::kBlue, tc);
      prof_.planner += cpu() - t0;
      ++prof_.decisions;
      for (std::uint32_t id = 0; id < static_cast<std::uint32_t>(sim::kMaxRobotsPerTeam) && id <= radio::kMaxRobotId;
           ++id) {
        if (!(tc.set_mask & (1u << id))) continue;
        const int idx = w.find(sim::TeamColor::kBlue, id);
        if (idx < 0) continue;
        sender_.update(setpoint_of(w.robot(idx), id, tc.cmd[id]), now_ns);
      }
    }
    const double t0 = cpu();
    if (const radio::Cycle* c = sender_.poll(now_ns)) deliver(*c, out);
    prof_.radio += cpu() - t0;
  }

 private:
  // Pushes every frame received by `now` (in receive order) and builds the world state.
  // false while no detection frame has been processed.
  bool fuse(double now) {
    const double t0 = cpu();
    std::stable_sort(pending_.begin(), pending_.end(),
                     [](const sim::CameraFrame& a, const sim::CameraFrame& b) { return a.t_receive < b.t_receive; });
    std::size_t n = 0;
    while (n < pending_.size() && pending_[n].t_receive <= now) {
      if (!packet_.ParseFromString(pending_[n].bytes))
        throw Error("full chain: a camera frame does not parse as SSL_WrapperPacket");
      vision_.push(packet_, pending_[n].t_receive);
      ++n;
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
    prof_.frames += n;
    bool ok = vision_.has_data();
    if (ok) {
      const vision::Snapshot& snap = vision_.snapshot(vision_.newest_capture() + s_.predict);
      world_.Clear();
      vision::build_world_state(snap, vision_.field(), vision_.model(), s_.world, &world_);
    }
    prof_.fusion += cpu() - t0;
    return ok;
  }

  static radio::Setpoint setpoint_of(const sim::SimRobot& r, std::uint32_t id, const sim::SimCommand& c) {
    radio::Setpoint sp;
    sp.id = static_cast<std::uint8_t>(id);
    Vec2 v = c.vel;
    if (c.frame == sim::SimCommand::Frame::kGlobal)
      v = Vec2(r.cos_o * c.vel.x() + r.sin_o * c.vel.y(), -r.sin_o * c.vel.x() + r.cos_o * c.vel.y());
    sp.vel_forward = static_cast<float>(v.x());
    sp.vel_left = static_cast<float>(v.y());
    sp.vel_angular = static_cast<float>(c.vel_angular);
    if (c.kick_speed > 0) {
      sp.kick = c.kick_angle > 0 ? radio::Kick::Chip : radio::Kick::Flat;
      sp.kick_speed = static_cast<float>(c.kick_speed);
    }
    sp.dribbler = static_cast<float>(std::clamp(c.dribbler, 0.0, 1.0));
    return sp;
  }

  // The cycle as the robots receive it: encoded into air frames and decoded again.
  void deliver(const radio::Cycle& c, sim::TeamCommands& out) const {
    std::uint8_t frames[radio::kMaxPacketsPerCycle][radio::kCommandFrameSize];
    const std::size_t n = radio::encode_cycle(c, frames);
    for (std::size_t p = 0; p < n; ++p) {
      radio::CommandFrame f;
      const radio::Status st = radio::decode_command(frames[p], radio::kCommandFrameSize, f);
      if (st != radio::Status::Ok)
        throw Error(std::string("full chain: the radio codec rejected its own frame: ") + radio::status_name(st));
      for (std::size_t i = 0; i < f.count; ++i) {
        const radio::Command& a = f.robots[i];
        sim::SimCommand sc;
        if (!(a.flags & radio::kFlagStop)) {
          sc = sim::SimCommand::local({radio::velocity_from_air(a.vx), radio::velocity_from_air(a.vy)},
                                      radio::angular_from_air(a.omega));
          if (a.trigger != radio::Trigger::Off && a.kick_speed > 0) {
            sc.kick_speed = radio::kick_speed_from_air(a.kick_speed);
            sc.kick_angle = a.kick_mode == radio::KickMode::Chip ? s_.chip_angle : 0.0;
          }
          sc.dribbler = radio::dribbler_from_air(a.dribbler);
        }
        out.set(a.id, sc);
      }
    }
  }

  double cpu() const { return profile_ ? thread_cpu() : 0.0; }

  const FullChainSettings& s_;
  sim::CameraRig rig_;
  vision::VisionFilter vision_;
  radio::Sender sender_;
  std::unique_ptr<plan::Controller> planner_;
  sim::Controller primitive_;
  std::vector<sim::CameraFrame> pending_;  // captured, not yet received
  SSL_WrapperPacket packet_;
  WorldState world_;
  ChainProfile prof_;
  std::mutex* profile_mutex_;
  ChainProfile* profile_;
};

}  // namespace

AttackerRunFactory make_full_chain_attackers(const BatchConfig& cfg, PlannerFactory planners,
                                             const FullChainSettings& settings, ChainProfile* profile) {
  auto s = std::make_shared<FullChainSettings>(settings);
  if (s->camera.count <= 0) s->camera.count = default_camera_count(cfg.rules.field);
  s->radio.yellow = false;  // our team is blue in the kick simulator
  for (const auto& p : cfg.policies)
    if (p.kind != Policy::Kind::kPrimitive && !planners)
      throw UsageError("policy '" + p.name() + "' needs the planner, which the full chain was not given");
  auto mutex = std::make_shared<std::mutex>();
  const Field field = cfg.rules.field;
  return [s, planners, mutex, profile, field](const KickSetup& k, const sim::World& world) -> AttackerRun {
    std::unique_ptr<plan::Controller> ctl;
    sim::Controller primitive;
    if (k.policy->kind == Policy::Kind::kPrimitive)
      primitive = primitive_attacker();
    else
      ctl = planners(k);
    const std::uint64_t camera_seed = Rng::derive(k.kick_seed, kCameraStream).next();
    auto chain = std::make_shared<Chain>(*s, field, world, camera_seed, std::move(ctl), std::move(primitive),
                                         mutex.get(), profile);
    AttackerRun run;
    // `s` and `planners` (the routine book) are kept alive by the closures for the kick.
    run.control = [chain, s, planners](const sim::World& w, const sim::RefereeModel& ref, sim::TeamColor,
                                       sim::TeamCommands& out) { chain->control(w, ref, out); };
    // The primitive routine has no vision input: no camera frames are made for it.
    if (k.policy->kind != Policy::Kind::kPrimitive) run.observe = [chain](const sim::World& w) { chain->observe(w); };
    return run;
  };
}

}  // namespace sslkit::eval
