#pragma once
// The full chain of `ssl-evaluate run` (the default mode), in process, per kick:
//
//   lib/sim physics (truth)
//     -> lib/sim CameraRig: SSL-Vision detection frames per camera (noise, misses,
//        ghosts, occlusion, capture/processing/network latency), serialized bytes
//     -> lib/vision VisionFilter + build_world_state: the fusion ssl-vision-fuse runs,
//        frames pushed in receive order once received; the state at the newest capture
//        (ssl-vision-fuse's default: no --predict)
//     -> lib/plan Controller (the same policies as --fast, fed with the fused world)
//     -> lib/radio Sender + encode_cycle -> 32-byte air frames -> decode_command: the
//        serial radio codec (codec.hpp v1) the robots decode, so our robots get the
//        commands with its fixed-point rounding and saturation
//     -> lib/sim physics
//
// The opponent (model_defender) keeps reading the truth: it stands for the other
// team's own perception. The primitive policy is lib/sim's scripted attacker, which
// has no vision input: it reads the truth (no camera frames are made for it), and only
// its commands (converted to the robot frame with the true orientation, as the robot's
// own gyro would) pass the radio.
//
// Seeds: the camera model's noise derives from the kick seed, so every kick is a
// pure function of (run seed, opponent, policy, index): identical for any thread
// count and --shard split.
#include <cstdint>
#include <string>

#include "eval/kick_sim.hpp"
#include "eval/planner_attacker.hpp"
#include "radio/sender.hpp"
#include "sim/camera.hpp"
#include "vision/vision_filter.hpp"
#include "vision/world_builder.hpp"

namespace sslkit::eval {

struct FullChainSettings {
  // Camera model; count 0: by field size as the league set up its cameras (4 over a
  // field up to 9 x 6 m, 8 over 12 x 9 m). Everything else is lib/sim's default.
  sim::CameraConfig camera{.count = 0};
  vision::VisionParams vision;         // ssl-vision-fuse's defaults
  vision::WorldBuilderOptions world;   // ssl-vision-fuse's defaults
  double predict = 0;                  // [s] state this far past the newest capture (--predict)
  radio::SenderConfig radio;           // ssl-radio's defaults: 60 Hz, 100 ms timeout
  double chip_angle = 0.7853981633974483;  // [rad] chip elevation (ssl-radio --chip-angle 45)
};

// Per-stage CPU time of one worker, summed over its kicks [s] (profiling; not in the report).
struct ChainProfile {
  double camera = 0;   // CameraRig::capture (detection + serialization)
  double fusion = 0;   // parse + VisionFilter::push + snapshot + build_world_state
  double planner = 0;  // Controller::step (or the primitive controller)
  double radio = 0;    // Sender + encode + decode
  std::uint64_t frames = 0, decisions = 0, kicks = 0;
  void add(const ChainProfile& o);
  // "full chain, 123 kicks: camera 1.2 ms/kick, fusion ..., frames/kick ..." (one line).
  std::string describe() const;
};

// The attackers of the configured policies through the full chain. `planners` may be
// empty when every policy is primitive. `profile`, if not null, receives the stage
// times of every kick played (thread-safe: each kick adds once at its end).
AttackerRunFactory make_full_chain_attackers(const BatchConfig& cfg, PlannerFactory planners,
                                             const FullChainSettings& settings = {},
                                             ChainProfile* profile = nullptr);

// The camera count the full chain uses on a field (settings.camera.count == 0).
int default_camera_count(const Field& f);

}  // namespace sslkit::eval
