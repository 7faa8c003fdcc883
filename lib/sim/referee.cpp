#include "sim/referee.hpp"

#include <cmath>

#include "core/time.hpp"
#include "ssl_gc_game_event.pb.h"
#include "ssl_gc_referee_message.pb.h"

namespace sslkit::sim {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kNone: return "none";
    case Outcome::kGoal: return "goal";
    case Outcome::kOwnGoal: return "own_goal";
    case Outcome::kInvalidGoal: return "invalid_goal";
    case Outcome::kBallOut: return "out";
    case Outcome::kPossessionLost: return "possession_lost";
    case Outcome::kDoubleTouch: return "double_touch";
    case Outcome::kTimeout: return "timeout";
    case Outcome::kPlacementFailed: return "placement_failed";
  }
  return "?";
}

namespace {


void set_vec(Vector2* v, const Vec3& p) {
  v->set_x(static_cast<float>(p.x()));
  v->set_y(static_cast<float>(p.y()));
}

}  // namespace

std::uint64_t RefereeModel::unix_us(double t) const {
  return static_cast<std::uint64_t>(std::max<std::int64_t>(0, cfg_.epoch_ns / 1000 + s_to_us(t)));
}

RefereeModel::RefereeModel(RefereeConfig cfg) : cfg_(std::move(cfg)) {
  if (!cfg_.rules.indirect_free_kicks) cfg_.indirect = false;
}

int RefereeModel::own_goal_side(TeamColor t) const {
  bool blue_right = cfg_.blue_on_positive_half;
  return (t == TeamColor::kBlue) == blue_right ? 1 : -1;
}

int RefereeModel::free_kick_command() const {
  bool blue = cfg_.kicking_team == TeamColor::kBlue;
  if (cfg_.indirect) return blue ? Referee::INDIRECT_FREE_BLUE : Referee::INDIRECT_FREE_YELLOW;
  return blue ? Referee::DIRECT_FREE_BLUE : Referee::DIRECT_FREE_YELLOW;
}

int RefereeModel::placement_command() const {
  return cfg_.kicking_team == TeamColor::kBlue ? Referee::BALL_PLACEMENT_BLUE : Referee::BALL_PLACEMENT_YELLOW;
}

void RefereeModel::issue(int command, double t, int next_command) {
  command_ = command;
  ++counter_;
  cmd_t_ = t;
  phase_t_ = t;
  next_command_ = next_command;
  cmd_changed_ = true;
}

void RefereeModel::start(const World& w) {
  double t = w.time();
  stage_start_ = t - cfg_.stage_elapsed;
  phase_ = RefPhase::kStop;
  outcome_ = Outcome::kNone;
  issue(Referee::STOP, t, cfg_.placement ? placement_command() : free_kick_command());
}

void RefereeModel::end(Outcome o, double t) {
  outcome_ = o;
  end_t_ = t;
  phase_ = RefPhase::kEnded;
  issue(Referee::STOP, t);
}

void RefereeModel::add_event(GameEvent&& e) {
  e.set_id("sim-" + std::to_string(++event_seq_));
  e.add_origin(cfg_.source_identifier);
  std::string bytes;
  e.SerializeToString(&bytes);
  events_.push_back(std::move(bytes));
}

void RefereeModel::update(const World& w) {
  const double t = w.time();
  const SimBall& ball = w.ball();
  const Vec2 bpos = ball.pos.head<2>();
  const RuleSet& rules = cfg_.rules;
  auto begin_free_kick = [&] {
    issue(free_kick_command(), t);
    fk_t_ = t;
    fk_ball_ = bpos;
    kicker_ = -1;
    other_touched_ = false;
    defender_touch_t_ = -1;
    phase_ = RefPhase::kFreeKick;
  };
  switch (phase_) {
    case RefPhase::kIdle:
    case RefPhase::kEnded:
      return;
    case RefPhase::kStop:
      if (t - phase_t_ >= cfg_.stop_duration) {
        if (cfg_.force_start) {
          issue(Referee::FORCE_START, t);
          phase_ = RefPhase::kRunning;
          in_play_t_ = fk_t_ = t;
          events_.clear();
        } else if (cfg_.placement) {
          issue(placement_command(), t, free_kick_command());
          placement_t_ = t;
          phase_ = RefPhase::kPlacement;
        } else {
          begin_free_kick();
        }
      }
      return;
    case RefPhase::kPlacement: {
      double dist = (bpos - cfg_.placement_target).norm();
      bool clear = ball.held_by < 0 && ball.vel.norm() < 0.1;
      for (const SimRobot& r : w.robots())
        if (r.present && (r.pos - bpos).norm() < r.spec->radius + w.field().ball_radius + 0.05) clear = false;
      if (dist <= rules.placement_tolerance && clear) {
        GameEvent e;
        e.set_type(GameEvent::PLACEMENT_SUCCEEDED);
        e.set_created_timestamp(unix_us(t));
        auto* p = e.mutable_placement_succeeded();
        p->set_by_team(static_cast<Team>(proto_team(cfg_.kicking_team)));
        p->set_time_taken(static_cast<float>(t - placement_t_));
        p->set_precision(static_cast<float>(dist));
        add_event(std::move(e));
        issue(Referee::STOP, t, free_kick_command());
        phase_ = RefPhase::kStopAfterPlacement;
      } else if (t - placement_t_ > rules.placement_time) {
        GameEvent e;
        e.set_type(GameEvent::PLACEMENT_FAILED);
        e.set_created_timestamp(unix_us(t));
        auto* p = e.mutable_placement_failed();
        p->set_by_team(static_cast<Team>(proto_team(cfg_.kicking_team)));
        p->set_remaining_distance(static_cast<float>(dist));
        add_event(std::move(e));
        end(Outcome::kPlacementFailed, t);
      }
      return;
    }
    case RefPhase::kStopAfterPlacement:
      if (t - phase_t_ >= cfg_.stop_after_placement) begin_free_kick();
      return;
    case RefPhase::kFreeKick:
    case RefPhase::kRunning:
      break;
  }
  if (cfg_.force_start) {
    // Free play: report goals and balls out, never end.
    for (const WorldEvent& e : w.events()) {
      if (e.type != EventType::kGoal && e.type != EventType::kBallOut) continue;
      GameEvent g;
      g.set_created_timestamp(unix_us(t));
      const Team by = static_cast<Team>(proto_team(e.robot >= 0 ? e.team : cfg_.kicking_team));
      if (e.type == EventType::kGoal) {
        TeamColor defending = own_goal_side(TeamColor::kBlue) == e.side ? TeamColor::kBlue : TeamColor::kYellow;
        g.set_type(GameEvent::GOAL);
        g.mutable_goal()->set_by_team(static_cast<Team>(proto_team(opponent(defending))));
        set_vec(g.mutable_goal()->mutable_location(), e.pos);
        ++score_[static_cast<int>(opponent(defending))];
      } else {
        g.set_type(e.touch_line ? GameEvent::BALL_LEFT_FIELD_TOUCH_LINE : GameEvent::BALL_LEFT_FIELD_GOAL_LINE);
        auto* o = e.touch_line ? g.mutable_ball_left_field_touch_line() : g.mutable_ball_left_field_goal_line();
        o->set_by_team(by);
        set_vec(o->mutable_location(), e.pos);
      }
      add_event(std::move(g));
    }
    return;
  }

  if (phase_ == RefPhase::kFreeKick &&
      ((bpos - fk_ball_).norm() >= rules.ball_in_play_distance || t - fk_t_ >= rules.free_kick_time)) {
    phase_ = RefPhase::kRunning;
    in_play_t_ = t;
    events_.clear();  // game events are "since the last running state"
  }

  const TeamColor att = cfg_.kicking_team;
  for (const WorldEvent& e : w.events()) {
    const Team by = static_cast<Team>(proto_team(e.team));
    switch (e.type) {
      case EventType::kKick:
      case EventType::kTouch:
      case EventType::kCapture: {
        if (e.type == EventType::kKick && e.vel.norm() > rules.max_ball_speed + 0.01) {
          GameEvent g;
          g.set_type(GameEvent::BOT_KICKED_BALL_TOO_FAST);
          g.set_created_timestamp(unix_us(t));
          auto* k = g.mutable_bot_kicked_ball_too_fast();
          k->set_by_team(by);
          k->set_by_bot(e.robot_id);
          set_vec(k->mutable_location(), e.pos);
          k->set_initial_ball_speed(static_cast<float>(e.vel.norm()));
          k->set_chipped(e.chip);
          add_event(std::move(g));
        }
        if (e.team == att) {
          if (kicker_ < 0) {
            kicker_ = e.robot;
          } else if (e.robot != kicker_) {
            other_touched_ = true;
          } else if (phase_ == RefPhase::kRunning && !other_touched_ && t > in_play_t_ + 0.05) {
            GameEvent g;
            g.set_type(GameEvent::ATTACKER_DOUBLE_TOUCHED_BALL);
            g.set_created_timestamp(unix_us(t));
            auto* d = g.mutable_attacker_double_touched_ball();
            d->set_by_team(by);
            d->set_by_bot(e.robot_id);
            set_vec(d->mutable_location(), e.pos);
            add_event(std::move(g));
            end(Outcome::kDoubleTouch, t);
            return;
          }
        } else {
          other_touched_ = true;
          if (e.type != EventType::kTouch) {
            end(Outcome::kPossessionLost, t);
            return;
          }
          defender_touch_t_ = t;
        }
        break;
      }
      case EventType::kGoal: {
        TeamColor defending = own_goal_side(TeamColor::kBlue) == e.side ? TeamColor::kBlue : TeamColor::kYellow;
        TeamColor scoring = opponent(defending);
        const SimRobot* last = e.robot >= 0 ? &w.robot(e.robot) : nullptr;
        bool by_scoring = last && last->team == scoring;
        bool invalid = scoring == att &&
                       ((by_scoring && w.max_height_since_touch() > w.config().ball.max_touch_height) ||
                        (cfg_.indirect && !other_touched_));
        GameEvent g;
        g.set_type(invalid ? GameEvent::INVALID_GOAL : GameEvent::GOAL);
        g.set_created_timestamp(unix_us(t));
        auto* gl = invalid ? g.mutable_invalid_goal() : g.mutable_goal();
        gl->set_by_team(static_cast<Team>(proto_team(scoring)));
        if (last) {
          gl->set_kicking_team(static_cast<Team>(proto_team(last->team)));
          gl->set_kicking_bot(last->id);
        }
        set_vec(gl->mutable_location(), e.pos);
        set_vec(gl->mutable_kick_location(), Vec3(fk_ball_.x(), fk_ball_.y(), 0));
        gl->set_max_ball_height(static_cast<float>(w.max_height_since_touch()));
        gl->set_last_touch_by_team(unix_us(w.last_touch_time()));
        add_event(std::move(g));
        if (invalid) {
          end(Outcome::kInvalidGoal, t);
        } else {
          ++score_[static_cast<int>(scoring)];
          end(scoring == att ? Outcome::kGoal : Outcome::kOwnGoal, t);
        }
        return;
      }
      case EventType::kBallOut: {
        GameEvent g;
        g.set_type(e.touch_line ? GameEvent::BALL_LEFT_FIELD_TOUCH_LINE : GameEvent::BALL_LEFT_FIELD_GOAL_LINE);
        g.set_created_timestamp(unix_us(t));
        auto* o = e.touch_line ? g.mutable_ball_left_field_touch_line() : g.mutable_ball_left_field_goal_line();
        o->set_by_team(e.robot >= 0 ? by : static_cast<Team>(proto_team(att)));
        if (e.robot >= 0) o->set_by_bot(e.robot_id);
        set_vec(o->mutable_location(), e.pos);
        add_event(std::move(g));
        end(Outcome::kBallOut, t);
        return;
      }
      default:
        break;
    }
  }
  if (phase_ == RefPhase::kRunning && kicker_ >= 0 && ball.held_by == kicker_ && !other_touched_ &&
      (bpos - fk_ball_).norm() > 2 * rules.ball_in_play_distance) {
    // Dribbling the ball on after it is in play is a double touch as well.
    GameEvent g;
    g.set_type(GameEvent::ATTACKER_DOUBLE_TOUCHED_BALL);
    g.set_created_timestamp(unix_us(t));
    auto* d = g.mutable_attacker_double_touched_ball();
    d->set_by_team(static_cast<Team>(proto_team(att)));
    d->set_by_bot(w.robot(kicker_).id);
    set_vec(d->mutable_location(), ball.pos);
    add_event(std::move(g));
    end(Outcome::kDoubleTouch, t);
    return;
  }
  if (defender_touch_t_ >= 0 && t - defender_touch_t_ > cfg_.deflection_grace) {
    end(Outcome::kPossessionLost, t);
    return;
  }
  if (t - fk_t_ > cfg_.episode_timeout) end(Outcome::kTimeout, t);
}

bool RefereeModel::poll(double t, Referee* msg) {
  if (phase_ == RefPhase::kIdle) return false;
  if (!cmd_changed_ && t - last_msg_t_ < cfg_.message_period - 1e-9) return false;
  cmd_changed_ = false;
  last_msg_t_ = t;
  fill(t, msg);
  return true;
}

void RefereeModel::fill(double t, Referee* msg) const {
  msg->Clear();
  msg->set_packet_timestamp(unix_us(t));
  msg->set_stage(Referee::NORMAL_FIRST_HALF);
  msg->set_stage_time_left(s_to_us(stage_start_ + cfg_.stage_time - t));
  msg->set_command(static_cast<Referee::Command>(command_));
  msg->set_command_counter(counter_);
  msg->set_command_timestamp(unix_us(cmd_t_));
  auto team = [&](Referee::TeamInfo* ti, TeamColor c) {
    bool blue = c == TeamColor::kBlue;
    ti->set_name(blue ? cfg_.blue_name : cfg_.yellow_name);
    ti->set_score(score_[static_cast<int>(c)]);
    ti->set_red_cards(0);
    ti->set_yellow_cards(0);
    ti->set_timeouts(4);
    ti->set_timeout_time(300000000u);
    ti->set_goalkeeper(blue ? cfg_.blue_goalkeeper : cfg_.yellow_goalkeeper);
    ti->set_foul_counter(0);
    ti->set_ball_placement_failures(0);
    ti->set_can_place_ball(true);
    ti->set_max_allowed_bots(static_cast<std::uint32_t>(cfg_.rules.robots_per_team));
    ti->set_bot_substitution_intent(false);
    ti->set_ball_placement_failures_reached(false);
    ti->set_bot_substitution_allowed(false);
  };
  team(msg->mutable_yellow(), TeamColor::kYellow);
  team(msg->mutable_blue(), TeamColor::kBlue);
  if (command_ == Referee::BALL_PLACEMENT_BLUE || command_ == Referee::BALL_PLACEMENT_YELLOW) {
    msg->mutable_designated_position()->set_x(static_cast<float>(m_to_mm(cfg_.placement_target.x())));
    msg->mutable_designated_position()->set_y(static_cast<float>(m_to_mm(cfg_.placement_target.y())));
    msg->set_current_action_time_remaining(s_to_us(cfg_.rules.placement_time - (t - placement_t_)));
  }
  msg->set_blue_team_on_positive_half(cfg_.blue_on_positive_half);
  if (next_command_ >= 0) msg->set_next_command(static_cast<Referee::Command>(next_command_));
  if (phase_ == RefPhase::kFreeKick || phase_ == RefPhase::kRunning)
    msg->set_current_action_time_remaining(s_to_us(cfg_.rules.free_kick_time - (t - fk_t_)));
  for (const std::string& e : events_) msg->add_game_events()->ParseFromString(e);
  msg->set_source_identifier(cfg_.source_identifier);
  msg->set_match_type(FRIENDLY);
}

}  // namespace sslkit::sim
