#pragma once
// Fitting an opponent defence model from SSL logs (`ssl-evaluate fit`).
//
// 1. Segments: lib/logcut's cutter finds every free-kick window (DIRECT_FREE_* /
//    INDIRECT_FREE_* until the next STOP or HALT); a window counts when the
//    free kick is for the OTHER team than --team, i.e. --team defends it.
// 2. Frames: vision detections (all cameras, latest per robot within 0.1 s)
//    sampled every 0.05 s, in the defender frame (defended goal at -x, from the
//    referee's blue_team_on_positive_half). Set-up frames run from the command
//    until the ball has moved 0.1 m (the kick); reaction frames 2.5 s after it.
// 3. Set-up fit: every family structure (goalie, 0-3 blockers, 0-4 wall robots,
//    0-4 markers, the rest zonal) is fitted on a subsample with an optimal
//    robot<->slot assignment per frame; zonal points by least squares on the
//    ball position, the other parameters by coordinate descent on the mean
//    position error; the two best structures are refined on all training
//    frames (and both marking rules tried). position_sigma is the residual.
// 4. Reaction fit: delay (first defender faster than 0.5 m/s after the kick,
//    median over kicks), speed (95th percentile), acceleration (90th percentile
//    of 0.1 s speed gains) and chase ("hold" when at most the goalie moves,
//    "ball" when two or more run at the ball, else "receiver").
// 5. Error: median defender position error [m] on held-out frames (every
//    second segment is held out; with a single segment, every second frame).
#include <string>
#include <vector>

#include "eval/defense_model.hpp"
#include "geom/field.hpp"

namespace sslkit::eval {

struct FitFrame {
  double t = 0;                  // [s] log time
  Vec2 ball = Vec2::Zero();      // defender frame [m]
  std::vector<Vec2> defenders;   // the fitted team
  std::vector<Vec2> attackers;   // the kicking team
};

struct FitSegment {
  std::string log;
  double t_command = 0, t_kick = -1;  // [s]; t_kick < 0: never kicked
  std::vector<FitFrame> setup;        // command .. kick
  std::vector<FitFrame> reaction;     // kick .. kick + 2.5 s
};

struct SegmentScan {
  std::vector<FitSegment> segments;
  Field field;                  // from the logs' geometry (else the rules' field)
  bool field_from_log = false;
  int free_kicks_seen = 0;      // free-kick windows of either team
  bool team_seen = false;       // --team appeared in a referee message
};

// Reads the logs (gzip or not) and collects the defending segments of `team`
// (a team name as the referee sends it, case-insensitive).
SegmentScan scan_logs(const std::vector<std::string>& logs, const std::string& team, const Field& fallback);

struct FitOptions {
  std::string name = "fitted";   // model name
  std::string team;              // for the description
  std::string rules = "2017";
  int max_structure_frames = 150;  // subsample for the structure search
  int max_fit_frames = 1500;       // cap of training frames for the refinement
};

struct FitReport {
  DefenseModel model;
  double train_median_error = 0;    // [m]
  double heldout_median_error = 0;  // [m]
  std::size_t segments = 0, train_frames = 0, heldout_frames = 0, reaction_kicks = 0;
  std::string structure;            // e.g. "goalie+1 blocker+2 wall+0 markers+2 zonal"
};

FitReport fit_defense(const SegmentScan& scan, const FitOptions& opt);

// Median over frames and defenders of the distance from each defender to its
// slot under `d` (optimal assignment per frame).
double median_position_error(const plan::DefenseSetup& d, const std::vector<const FitFrame*>& frames,
                             const Field& field);

}  // namespace sslkit::eval
