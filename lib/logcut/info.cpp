#include "logcut/info.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "logcut/time_spec.hpp"
#include "logcut/wire.hpp"
#include "ssl_vision_wrapper.pb.h"
#include "ssl_vision_wrapper_legacy.pb.h"

namespace sslkit::logcut {
namespace {

bool is_restart(int command) {
  return command >= 4 && command <= 11;  // kick-offs, penalties, direct and indirect free kicks
}

const char* restart_kind(int command) {
  if (command == 4 || command == 5) return "kick-off";
  if (command == 6 || command == 7) return "penalty";
  if (command == 8 || command == 9) return "direct free kick";
  return "indirect free kick";
}

// The most confident ball of a detection frame [m].
bool best_ball(const SSL_DetectionFrame& f, double& x, double& y) {
  int best = -1;
  for (int i = 0; i < f.balls_size(); ++i)
    if (best < 0 || f.balls(i).confidence() > f.balls(best).confidence()) best = i;
  if (best < 0) return false;
  x = static_cast<double>(f.balls(best).x()) * 1e-3;  // vision mm -> m
  y = static_cast<double>(f.balls(best).y()) * 1e-3;
  return true;
}

std::string rel(std::int64_t t, std::int64_t start) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "+%.3f s", static_cast<double>(t - start) * 1e-9);
  return buf;
}

}  // namespace

double CameraStats::rate_hz() const {
  if (frames < 2 || last_ns <= first_ns) return 0;
  return static_cast<double>(frames - 1) / (static_cast<double>(last_ns - first_ns) * 1e-9);
}

void InfoCollector::add(const Item& item) {
  const LogRecord& r = item.rec;  // fields; the bytes are item.payload()
  if (r.type == kIndexType) {
    ++info_.index_records;
    return;
  }
  ++info_.messages;
  ++info_.counts[r.type];
  if (!any_ || r.t_ns < info_.start_ns) info_.start_ns = r.t_ns;
  if (!any_ || r.t_ns > info_.end_ns) info_.end_ns = r.t_ns;
  any_ = true;
  if (r.type == kVisionType || r.type == kLegacyType) {
    VisionScan s = scan_vision(item.payload());
    if (s.ok && s.has_detection) {
      auto [it, fresh] = cams_.try_emplace(s.camera_id);
      CameraStats& c = it->second;
      if (fresh) {
        c.id = s.camera_id;
        c.first_ns = r.t_ns;
      }
      ++c.frames;
      c.last_ns = r.t_ns;
      if (s.balls > 0) {
        last_ball_payload_.assign(item.payload());
        last_ball_t_ = r.t_ns;
        last_ball_type_ = r.type;
      }
    }
  } else if (r.type == kRefereeType) {
    RefereeUpdate u = ref_.update(item.payload());
    if (!u.parsed) return;
    if (u.names_changed) info_.teams.push_back({r.t_ns, ref_.yellow_name(), ref_.blue_name()});
    if (u.stage_changed) info_.stages.push_back({r.t_ns, ref_.stage()});
    if (u.new_command && is_restart(ref_.command())) {
      Restart rs;
      rs.t_ns = r.t_ns;
      rs.command = ref_.command();
      rs.colour = command_colour(rs.command);
      rs.team = ref_.name_of(rs.colour);
      if (!last_ball_payload_.empty()) {
        SSL_DetectionFrame frame;
        bool ok;
        if (last_ball_type_ == kVisionType) {
          SSL_WrapperPacket w;
          ok = w.ParsePartialFromString(last_ball_payload_);
          frame = w.detection();
        } else {
          RoboCup2014Legacy::Wrapper::SSL_WrapperPacket w;
          ok = w.ParsePartialFromString(last_ball_payload_);
          frame = w.detection();
        }
        if (ok && best_ball(frame, rs.ball_x, rs.ball_y)) {
          rs.has_ball = true;
          rs.ball_age_ns = r.t_ns - last_ball_t_;
        }
      }
      info_.restarts.push_back(rs);
    }
    for (int k = 0; k < 2; ++k) {
      int delta = k == 0 ? u.yellow_goals : u.blue_goals;
      if (delta == 0) continue;
      Goal g;
      g.t_ns = r.t_ns;
      g.colour = k == 0 ? Colour::kYellow : Colour::kBlue;
      g.team = ref_.name_of(g.colour);
      g.yellow_score = ref_.yellow_score();
      g.blue_score = ref_.blue_score();
      g.revoked = delta < 0;
      info_.goals.push_back(g);
    }
  }
}

LogInfo InfoCollector::result() const {
  LogInfo out = info_;
  out.cameras.clear();
  for (const auto& [id, c] : cams_) out.cameras.push_back(c);
  return out;
}

std::string format_info_text(const LogInfo& in) {
  std::ostringstream o;
  char buf[160];
  for (const auto& f : in.inputs) o << "file:      " << f << "\n";
  if (in.messages == 0) {
    o << "messages:  0\n";
  } else {
    o << "start:     " << format_iso_time(in.start_ns) << "\n";
    o << "end:       " << format_iso_time(in.end_ns) << "\n";
    o << "duration:  " << format_seconds(in.duration_ns()) << "\n";
    o << "messages:  " << in.messages;
    const char* sep = " (";
    for (const auto& [kind, n] : in.counts) {
      o << sep << kind_name(kind) << " " << n;
      sep = ", ";
    }
    o << ")\n";
  }
  if (in.index_records) o << "index:     yes\n";
  if (!in.cameras.empty()) {
    o << "cameras:\n";
    for (const auto& c : in.cameras) {
      std::snprintf(buf, sizeof buf, "  %2u  %7.2f Hz  %llu frames\n", c.id, c.rate_hz(),
                    static_cast<unsigned long long>(c.frames));
      o << buf;
    }
  }
  if (!in.teams.empty()) {
    o << "teams:\n";
    for (const auto& t : in.teams)
      o << "  " << rel(t.t_ns, in.start_ns) << "  yellow: " << t.yellow << "  blue: " << t.blue << "\n";
  }
  if (!in.stages.empty()) {
    o << "stages:\n";
    for (const auto& s : in.stages) o << "  " << rel(s.t_ns, in.start_ns) << "  " << stage_name(s.stage) << "\n";
  }
  o << "restarts:  " << in.restarts.size() << "\n";
  for (const auto& r : in.restarts) {
    o << "  " << rel(r.t_ns, in.start_ns) << "  " << command_name(r.command) << " (" << restart_kind(r.command)
      << ", " << colour_name(r.colour) << (r.team.empty() ? "" : " " + r.team) << ")";
    if (r.has_ball) {
      std::snprintf(buf, sizeof buf, "  ball (%.3f, %.3f) m", r.ball_x, r.ball_y);
      o << buf;
    } else {
      o << "  ball unknown";
    }
    o << "\n";
  }
  o << "goals:     " << in.goals.size() << "\n";
  for (const auto& g : in.goals)
    o << "  " << rel(g.t_ns, in.start_ns) << "  " << (g.revoked ? "revoked: " : "") << colour_name(g.colour)
      << (g.team.empty() ? "" : " " + g.team) << "  " << g.yellow_score << ":" << g.blue_score
      << " (yellow:blue)\n";
  if (in.damage_count) {
    o << "damage:    " << in.damage_count << " damaged stretch(es) skipped\n";
    for (const auto& d : in.damage) o << "  " << d << "\n";
  }
  return o.str();
}

nlohmann::json info_to_json(const LogInfo& in) {
  using nlohmann::json;
  json j;
  j["inputs"] = in.inputs;
  j["messages"] = in.messages;
  if (in.messages) {
    j["start_ns"] = in.start_ns;
    j["end_ns"] = in.end_ns;
    j["start"] = format_iso_time(in.start_ns);
    j["end"] = format_iso_time(in.end_ns);
    j["duration_s"] = static_cast<double>(in.duration_ns()) * 1e-9;
  }
  json counts = json::object();
  for (const auto& [kind, n] : in.counts) counts[kind_name(kind)] = n;
  j["counts"] = counts;
  j["indexed"] = in.index_records > 0;
  json cams = json::array();
  for (const auto& c : in.cameras) cams.push_back({{"id", c.id}, {"frames", c.frames}, {"rate_hz", c.rate_hz()}});
  j["cameras"] = cams;
  json teams = json::array();
  for (const auto& t : in.teams)
    teams.push_back({{"t_ns", t.t_ns}, {"yellow", t.yellow}, {"blue", t.blue}});
  j["teams"] = teams;
  json stages = json::array();
  for (const auto& s : in.stages) stages.push_back({{"t_ns", s.t_ns}, {"stage", stage_name(s.stage)}});
  j["stages"] = stages;
  json restarts = json::array();
  for (const auto& r : in.restarts) {
    json e = {{"t_ns", r.t_ns},
              {"t_rel_s", static_cast<double>(r.t_ns - in.start_ns) * 1e-9},
              {"command", command_name(r.command)},
              {"kind", restart_kind(r.command)},
              {"colour", colour_name(r.colour)},
              {"team", r.team}};
    if (r.has_ball) {
      e["ball"] = {{"x", r.ball_x}, {"y", r.ball_y}};
      e["ball_age_s"] = static_cast<double>(r.ball_age_ns) * 1e-9;
    } else {
      e["ball"] = nullptr;
    }
    restarts.push_back(e);
  }
  j["restarts"] = restarts;
  json goals = json::array();
  for (const auto& g : in.goals)
    goals.push_back({{"t_ns", g.t_ns},
                     {"t_rel_s", static_cast<double>(g.t_ns - in.start_ns) * 1e-9},
                     {"colour", colour_name(g.colour)},
                     {"team", g.team},
                     {"yellow_score", g.yellow_score},
                     {"blue_score", g.blue_score},
                     {"revoked", g.revoked}});
  j["goals"] = goals;
  j["damage_count"] = in.damage_count;
  j["damage"] = in.damage;
  return j;
}

}  // namespace sslkit::logcut
