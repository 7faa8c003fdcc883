#pragma once
// Statistics of one or more logs (`ssl-logcut info`): times, message counts,
// cameras and their frame rates, teams, stages, restarts (with the ball position
// from the latest vision ball) and goals (from score changes).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "logcut/item.hpp"
#include "logcut/names.hpp"
#include "logcut/referee_state.hpp"

namespace sslkit::logcut {

struct CameraStats {
  std::uint32_t id = 0;
  std::uint64_t frames = 0;
  std::int64_t first_ns = 0, last_ns = 0;  // log times of the first and last frame
  double rate_hz() const;                  // frames per second over the span (0 if < 2 frames)
};

struct TeamsSeen {
  std::int64_t t_ns = 0;
  std::string yellow, blue;
};

struct StageChange {
  std::int64_t t_ns = 0;
  int stage = 0;
};

struct Restart {
  std::int64_t t_ns = 0;
  int command = 0;
  Colour colour = Colour::kNone;
  std::string team;          // name of the team with the restart
  bool has_ball = false;
  double ball_x = 0, ball_y = 0;  // latest vision ball [m], vision frame
  std::int64_t ball_age_ns = 0;   // how old that ball detection was at the restart
};

struct Goal {
  std::int64_t t_ns = 0;
  Colour colour = Colour::kNone;
  std::string team;
  std::uint32_t yellow_score = 0, blue_score = 0;
  bool revoked = false;  // the score went down (a goal was taken back)
};

struct LogInfo {
  std::vector<std::string> inputs;
  std::uint64_t messages = 0;  // without index records
  std::int64_t start_ns = 0, end_ns = 0;
  std::map<int, std::uint64_t> counts;  // by kind (names.hpp)
  std::uint64_t index_records = 0;
  std::vector<CameraStats> cameras;     // by id
  std::vector<TeamsSeen> teams;
  std::vector<StageChange> stages;
  std::vector<Restart> restarts;
  std::vector<Goal> goals;
  std::uint64_t damage_count = 0;       // damaged stretches skipped by the readers
  std::vector<std::string> damage;      // their descriptions (first ones)
  std::int64_t duration_ns() const { return end_ns - start_ns; }
};

class InfoCollector {
 public:
  void add(const Item& item);
  // The statistics so far (cameras sorted by id).
  LogInfo result() const;
  LogInfo& info() { return info_; }

 private:
  LogInfo info_;
  bool any_ = false;
  RefereeState ref_;
  std::map<std::uint32_t, CameraStats> cams_;
  std::string last_ball_payload_;  // latest vision packet with a ball (parsed on demand)
  std::int64_t last_ball_t_ = 0;
  int last_ball_type_ = 0;
};

std::string format_info_text(const LogInfo& info);
nlohmann::json info_to_json(const LogInfo& info);

}  // namespace sslkit::logcut
