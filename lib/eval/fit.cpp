#include "eval/fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "core/diag.hpp"
#include "core/error.hpp"
#include "io/log_file.hpp"
#include "logcut/cutter.hpp"
#include "logcut/names.hpp"
#include "logcut/referee_state.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"

namespace sslkit::eval {

namespace {

constexpr double kSample = 0.05;      // [s] frame spacing
constexpr double kSeenWithin = 0.1;   // [s] a robot older than this is not in the frame
constexpr double kKickMove = 0.1;     // [m] the ball moved: kicked
constexpr double kReactionSpan = 2.5; // [s]
constexpr double kMaxSegment = 15.0;  // [s] after the command, frames are ignored

// ---------------------------------------------------------------- segments

struct Seen {
  Vec2 pos = Vec2::Zero();
  double t = -1e300;
};

// Collects one cutter segment, then turns it into a FitSegment.
class Collector : public logcut::SegmentSink {
 public:
  Collector(std::string team, std::string log, SegmentScan& scan) : team_(std::move(team)), log_(std::move(log)), scan_(scan) {}

  void begin_segment(int) override {
    seg_ = FitSegment{};
    seg_.log = log_;
    kicking_ = logcut::Colour::kNone;
    ours_ = logcut::Colour::kNone;
    have_cmd_ = false;
    robots_[0].clear();
    robots_[1].clear();
    ball_ = Seen{};
    next_sample_ = -1;
  }

  void write(const logcut::Item& item) override {
    const auto& rec = item.rec;
    if (rec.type == static_cast<int>(LogType::kRefbox2013)) {
      Referee ref;
      if (!ref.ParseFromString(rec.payload)) return;
      state_.update(rec.payload);
      scan_.team_seen |= state_.colour_of(team_) != logcut::Colour::kNone;
      if (!have_cmd_) {
        auto c = logcut::command_colour(state_.command());
        std::string name = logcut::command_name(state_.command());
        if (name.find("FREE") != std::string::npos && c != logcut::Colour::kNone) {
          have_cmd_ = true;
          kicking_ = c;
          ours_ = state_.colour_of(team_);
          blue_positive_ = ref.has_blue_team_on_positive_half() && ref.blue_team_on_positive_half();
          seg_.t_command = static_cast<double>(rec.t_ns) * 1e-9;
          ++scan_.free_kicks_seen;
        }
      }
      return;
    }
    if (rec.type != static_cast<int>(LogType::kVision2014)) return;
    SSL_WrapperPacket w;
    if (!w.ParseFromString(rec.payload)) return;
    if (w.has_geometry() && !scan_.field_from_log) {
      scan_.field = Field::from_geometry(w.geometry().field(), scan_.field);
      scan_.field_from_log = true;
    }
    if (!w.has_detection() || !have_cmd_) return;
    const auto& d = w.detection();
    const double t = static_cast<double>(rec.t_ns) * 1e-9;
    auto take = [&](int team, const google::protobuf::RepeatedPtrField<SSL_DetectionRobot>& rs) {
      for (const auto& r : rs)
        if (r.has_robot_id()) robots_[team][r.robot_id()] = {Vec2(mm_to_m(r.x()), mm_to_m(r.y())), t};
    };
    take(0, d.robots_yellow());
    take(1, d.robots_blue());
    double best = -1;
    for (const auto& b : d.balls())
      if (double{b.confidence()} > best) best = b.confidence(), ball_ = {Vec2(mm_to_m(b.x()), mm_to_m(b.y())), t};
    if (next_sample_ < 0) next_sample_ = t;
    while (t >= next_sample_) {
      sample(next_sample_);
      next_sample_ += kSample;
    }
  }

  void end_segment() override {
    if (!have_cmd_ || ours_ == logcut::Colour::kNone || kicking_ == ours_) return;
    if (seg_.setup.empty()) return;
    scan_.segments.push_back(std::move(seg_));
  }

 private:
  void sample(double t) {
    if (t - seg_.t_command > kMaxSegment || t - ball_.t > kSeenWithin) return;
    // Defender frame: the fitted team's goal at -x.
    const bool ours_blue = ours_ == logcut::Colour::kBlue;
    const double goal_side = (ours_blue == blue_positive_) ? 1.0 : -1.0;
    const double k = -goal_side;
    FitFrame f;
    f.t = t;
    f.ball = k * ball_.pos;
    for (int team = 0; team < 2; ++team) {
      bool defending = (team == 1) == ours_blue;
      for (const auto& [id, s] : robots_[team]) {
        if (t - s.t > kSeenWithin) continue;
        (defending ? f.defenders : f.attackers).push_back(k * s.pos);
      }
    }
    if (f.defenders.empty()) return;
    if (seg_.t_kick < 0) {
      if (!seg_.setup.empty() && (f.ball - seg_.setup.front().ball).norm() > kKickMove) seg_.t_kick = t;
    }
    if (seg_.t_kick < 0) seg_.setup.push_back(std::move(f));
    else if (t - seg_.t_kick <= kReactionSpan) seg_.reaction.push_back(std::move(f));
  }

  std::string team_, log_;
  SegmentScan& scan_;
  logcut::RefereeState state_;
  FitSegment seg_;
  logcut::Colour kicking_ = logcut::Colour::kNone, ours_ = logcut::Colour::kNone;
  bool have_cmd_ = false, blue_positive_ = false;
  std::map<std::uint32_t, Seen> robots_[2];
  Seen ball_;
  double next_sample_ = -1;
};

// ---------------------------------------------------------------- assignment

// Minimum total distance matching of actual defenders to predicted slots (bitmask DP,
// exact; n <= 12). Returns the per-defender distances (unmatched defenders: none).
std::vector<double> match(const std::vector<Vec2>& actual, const std::vector<Vec2>& pred,
                          std::vector<int>* slot_of = nullptr) {
  const int na = static_cast<int>(std::min<std::size_t>(actual.size(), 12));
  const int np = static_cast<int>(std::min<std::size_t>(pred.size(), 12));
  std::vector<double> out;
  if (slot_of) slot_of->assign(actual.size(), -1);
  if (na == 0 || np == 0) return out;
  // Assign min(na, np) of them: iterate over the smaller side as the "rows".
  const bool rows_actual = na <= np;
  const int nr = rows_actual ? na : np, nc = rows_actual ? np : na;
  auto cost = [&](int r, int c) {
    return rows_actual ? (actual[static_cast<std::size_t>(r)] - pred[static_cast<std::size_t>(c)]).norm()
                       : (actual[static_cast<std::size_t>(c)] - pred[static_cast<std::size_t>(r)]).norm();
  };
  const std::size_t states = std::size_t{1} << nc;
  std::vector<double> dp(states, std::numeric_limits<double>::infinity());
  std::vector<std::int16_t> choice(states, -1);
  dp[0] = 0;
  for (std::size_t mask = 0; mask < states; ++mask) {
    if (!std::isfinite(dp[mask])) continue;
    int r = __builtin_popcountll(mask);
    if (r >= nr) continue;
    for (int c = 0; c < nc; ++c) {
      if (mask & (std::size_t{1} << c)) continue;
      std::size_t m2 = mask | (std::size_t{1} << c);
      double v = dp[mask] + cost(r, c);
      if (v < dp[m2]) dp[m2] = v, choice[m2] = static_cast<std::int16_t>(c);
    }
  }
  std::size_t best = 0;
  double bv = std::numeric_limits<double>::infinity();
  for (std::size_t mask = 0; mask < states; ++mask)
    if (__builtin_popcountll(mask) == nr && dp[mask] < bv) bv = dp[mask], best = mask;
  for (std::size_t mask = best; mask;) {
    int c = choice[mask];
    std::size_t prev = mask & ~(std::size_t{1} << c);
    int r = __builtin_popcountll(prev);
    out.push_back(cost(r, c));
    if (slot_of) {
      if (rows_actual) (*slot_of)[static_cast<std::size_t>(r)] = c;
      else (*slot_of)[static_cast<std::size_t>(c)] = r;
    }
    mask = prev;
  }
  return out;
}

std::vector<Vec2> predict(const plan::DefenseSetup& d, const FitFrame& f, const Field& field) {
  plan::DefenseInput in;
  in.ball = f.ball;
  in.attackers = f.attackers;
  in.field = field;
  in.keep_out = 0;  // see model_defender.cpp: the keep-out is the referee's, not the fit's
  auto ps = plan::defense_positions(d, in, static_cast<int>(f.defenders.size()));
  std::vector<Vec2> out;
  out.reserve(ps.size());
  for (const auto& p : ps) out.push_back(p.pos);
  return out;
}

double mean_error(const plan::DefenseSetup& d, const std::vector<const FitFrame*>& frames, const Field& field) {
  double sum = 0;
  std::size_t n = 0;
  for (const FitFrame* f : frames) {
    auto e = match(f->defenders, predict(d, *f, field));
    for (double x : e) sum += x;
    n += e.size();
    // Defenders without a slot count as 1 m off (a structure with too few slots is wrong).
    n += f->defenders.size() - e.size();
    sum += static_cast<double>(f->defenders.size() - e.size());
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  double hi = v[m];
  if (v.size() % 2) return hi;
  double lo = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m));
  return 0.5 * (lo + hi);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  std::size_t i = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1));
  return v[i];
}

// Least squares p = base + gain * ball per axis; gain 0 where the ball hardly varies.
plan::DefenseSetup::Zonal regress(const std::vector<std::pair<Vec2, Vec2>>& pairs) {
  plan::DefenseSetup::Zonal z;
  if (pairs.empty()) return z;
  for (int ax = 0; ax < 2; ++ax) {
    double mb = 0, mp = 0;
    for (const auto& [b, p] : pairs) mb += b[ax], mp += p[ax];
    mb /= static_cast<double>(pairs.size());
    mp /= static_cast<double>(pairs.size());
    double sbb = 0, sbp = 0;
    for (const auto& [b, p] : pairs) sbb += (b[ax] - mb) * (b[ax] - mb), sbp += (b[ax] - mb) * (p[ax] - mp);
    double g = sbb > 0.05 * static_cast<double>(pairs.size()) ? std::clamp(sbp / sbb, -1.0, 1.0) : 0.0;
    z.gain[ax] = g;
    z.base[ax] = mp - g * mb;
  }
  return z;
}

// Assigns, then refits every zonal point from the defenders assigned to it.
void refit_zonal(plan::DefenseSetup& d, const std::vector<const FitFrame*>& frames, const Field& field) {
  if (d.zonal.empty()) return;
  std::vector<std::vector<std::pair<Vec2, Vec2>>> pairs(d.zonal.size());
  plan::DefenseInput in;
  in.field = field;
  in.keep_out = 0;
  for (const FitFrame* f : frames) {
    in.ball = f->ball;
    in.attackers = f->attackers;
    auto ps = plan::defense_positions(d, in, static_cast<int>(f->defenders.size()));
    std::vector<Vec2> pred;
    for (const auto& p : ps) pred.push_back(p.pos);
    std::vector<int> slot;
    match(f->defenders, pred, &slot);
    // Zonal slots are the last ones, in order (cycling if more robots than points).
    std::size_t first_zonal = 0;
    while (first_zonal < ps.size() && ps[first_zonal].role != plan::DefenseRole::kZonal) ++first_zonal;
    for (std::size_t i = 0; i < slot.size(); ++i) {
      if (slot[i] < 0 || static_cast<std::size_t>(slot[i]) < first_zonal) continue;
      std::size_t z = (static_cast<std::size_t>(slot[i]) - first_zonal) % d.zonal.size();
      pairs[z].push_back({f->ball, f->defenders[i]});
    }
  }
  for (std::size_t z = 0; z < d.zonal.size(); ++z)
    if (!pairs[z].empty()) d.zonal[z] = regress(pairs[z]);
}

// A scalar parameter of a set-up, with its bounds and search step.
struct Param {
  double* v;
  double lo, hi, step;
};

std::vector<Param> params_of(plan::DefenseSetup& d) {
  std::vector<Param> ps;
  if (d.goalie.enabled) ps.push_back({&d.goalie.depth, 0.0, 1.5, 0.2});
  for (auto& b : d.blockers) {
    ps.push_back({&b.distance, 0.55, 3.0, 0.2});
    ps.push_back({&b.angle, -1.2, 1.2, 0.15});
  }
  if (d.wall.count > 0) {
    ps.push_back({&d.wall.spacing, 0.1, 0.8, 0.1});
    ps.push_back({&d.wall.offset, 0.0, 1.0, 0.15});
  }
  if (d.marking.count > 0) ps.push_back({&d.marking.goal_side, 0.1, 1.5, 0.2});
  return ps;
}

double descend(plan::DefenseSetup& d, const std::vector<const FitFrame*>& frames, const Field& field, int rounds) {
  double best = mean_error(d, frames, field);
  auto ps = params_of(d);
  for (int r = 0; r < rounds; ++r) {
    bool any = false;
    for (auto& p : ps) {
      for (double dir : {1.0, -1.0}) {
        double old = *p.v;
        *p.v = std::clamp(old + dir * p.step, p.lo, p.hi);
        double e = mean_error(d, frames, field);
        if (e + 1e-9 < best) {
          best = e;
          any = true;
          break;
        }
        *p.v = old;
      }
    }
    if (!any)
      for (auto& p : ps) p.step *= 0.5;
    if (!d.zonal.empty() && r % 2 == 1) {
      refit_zonal(d, frames, field);
      best = mean_error(d, frames, field);
    }
  }
  return best;
}

// Initial zonal points: the defenders the other families leave unexplained,
// clustered by k-means (deterministic start: spread along y).
void init_zonal(plan::DefenseSetup& d, int nz, const std::vector<const FitFrame*>& frames, const Field& field) {
  plan::DefenseSetup fixed = d;
  fixed.zonal.clear();
  std::vector<Vec2> left;
  for (const FitFrame* f : frames) {
    auto pred = predict(fixed, *f, field);
    std::vector<int> slot;
    match(f->defenders, pred, &slot);
    for (std::size_t i = 0; i < slot.size(); ++i)
      if (slot[i] < 0) left.push_back(f->defenders[i]);
  }
  d.zonal.clear();
  if (nz <= 0) return;
  if (left.empty()) left.push_back(Vec2(-field.half_length() / 2, 0));
  std::sort(left.begin(), left.end(), [](const Vec2& a, const Vec2& b) { return a.y() < b.y(); });
  std::vector<Vec2> c(static_cast<std::size_t>(nz));
  for (int k = 0; k < nz; ++k)
    c[static_cast<std::size_t>(k)] = left[std::min(left.size() - 1, (static_cast<std::size_t>(2 * k + 1) * left.size()) / static_cast<std::size_t>(2 * nz))];
  for (int it = 0; it < 10; ++it) {
    std::vector<Vec2> sum(c.size(), Vec2::Zero());
    std::vector<int> cnt(c.size(), 0);
    for (const Vec2& p : left) {
      std::size_t bi = 0;
      for (std::size_t k = 1; k < c.size(); ++k)
        if ((p - c[k]).squaredNorm() < (p - c[bi]).squaredNorm()) bi = k;
      sum[bi] += p;
      ++cnt[bi];
    }
    for (std::size_t k = 0; k < c.size(); ++k)
      if (cnt[k]) c[k] = sum[k] / cnt[k];
  }
  for (const Vec2& p : c) d.zonal.push_back({p, Vec2::Zero()});
  refit_zonal(d, frames, field);
}

plan::DefenseSetup structure(int nb, int nw, int nm, int nz, bool goalie, const std::string& rule) {
  plan::DefenseSetup d;
  d.goalie.enabled = goalie;
  d.goalie.depth = 0.3;
  d.blockers.clear();
  static const double angles[3][3] = {{0, 0, 0}, {0.2, -0.2, 0}, {0, 0.34, -0.34}};
  for (int i = 0; i < nb; ++i) d.blockers.push_back({0.65, angles[nb - 1][i]});
  d.wall.count = nw;
  d.wall.spacing = 0.22;
  d.wall.offset = 0.1;
  d.marking.count = nm;
  d.marking.rule = rule;
  d.marking.goal_side = 0.35;
  d.zonal.clear();
  (void)nz;
  return d;
}

std::string describe(const plan::DefenseSetup& d) {
  std::ostringstream o;
  o << (d.goalie.enabled ? "goalie+" : "") << d.blockers.size() << " blockers+" << d.wall.count << " wall+"
    << d.marking.count << " markers (" << d.marking.rule << ")+" << d.zonal.size() << " zonal";
  return o.str();
}

std::vector<const FitFrame*> subsample(const std::vector<const FitFrame*>& all, std::size_t n) {
  if (all.size() <= n) return all;
  std::vector<const FitFrame*> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(all[i * all.size() / n]);
  return out;
}

void fit_reaction(const std::vector<FitSegment>& segs, plan::DefenseSetup::Reaction& r, std::size_t* kicks) {
  std::vector<double> delays, speeds, accs;
  std::vector<int> movers_at_ball, movers;
  for (const auto& s : segs) {
    if (s.t_kick < 0 || s.reaction.size() < 4) continue;
    ++*kicks;
    double first = -1;
    int moving_to_ball = 0, moving = 0;
    // Match defenders frame to frame by nearest neighbour (ids are not kept in frames).
    for (std::size_t i = 1; i < s.reaction.size(); ++i) {
      const FitFrame& a = s.reaction[i - 1];
      const FitFrame& b = s.reaction[i];
      double dt = b.t - a.t;
      if (dt <= 0) continue;
      for (const Vec2& p : b.defenders) {
        double bd = 1e9;
        Vec2 q = p;
        for (const Vec2& o : a.defenders)
          if ((o - p).norm() < bd) bd = (o - p).norm(), q = o;
        if (bd > 0.5) continue;
        double v = bd / dt;
        speeds.push_back(v);
        if (v > 0.5 && first < 0) first = a.t - s.t_kick;
        // 0.5 s after the kick: who moves, and towards the ball?
        if (std::abs(b.t - s.t_kick - 0.8) < kSample / 2 && v > 0.5) {
          ++moving;
          Vec2 dir = (p - q) / std::max(bd, 1e-9);
          Vec2 tb = b.ball - p;
          if (tb.norm() > 1e-6 && dir.dot(tb.normalized()) > 0.7) ++moving_to_ball;
        }
      }
    }
    if (first >= 0) delays.push_back(first);
    movers.push_back(moving);
    movers_at_ball.push_back(moving_to_ball);
    // Speed gains over 0.1 s windows (frames are 0.05 s apart).
    for (std::size_t i = 2; i + 1 < s.reaction.size(); ++i) {
      auto speed_of = [&](std::size_t k, const Vec2& p, Vec2* nearest) {
        double bd = 1e9;
        for (const Vec2& o : s.reaction[k - 1].defenders)
          if ((o - p).norm() < bd) bd = (o - p).norm(), *nearest = o;
        return bd / std::max(1e-6, s.reaction[k].t - s.reaction[k - 1].t);
      };
      for (const Vec2& p : s.reaction[i + 1].defenders) {
        Vec2 q1 = Vec2::Zero(), q0 = Vec2::Zero();
        double v1 = speed_of(i + 1, p, &q1);
        double v0 = speed_of(i, q1, &q0);
        double dt = s.reaction[i + 1].t - s.reaction[i - 1].t;
        if (v1 < 6 && v0 < 6 && v1 > v0 && dt > 0) accs.push_back((v1 - v0) / dt);
      }
    }
  }
  if (!delays.empty()) r.delay = std::clamp(median(delays), 0.0, 3.0);
  if (!speeds.empty()) r.vel = std::clamp(percentile(speeds, 0.95), 0.3, 6.0);
  if (!accs.empty()) r.acc = std::clamp(percentile(accs, 0.9), 0.5, 10.0);
  if (!movers.empty()) {
    std::vector<double> m(movers.begin(), movers.end()), mb(movers_at_ball.begin(), movers_at_ball.end());
    double mm = median(m), mbb = median(mb);
    r.chase = mm <= 1.0 ? "hold" : mbb >= 2.0 ? "ball" : "receiver";
  }
}

}  // namespace

SegmentScan scan_logs(const std::vector<std::string>& logs, const std::string& team, const Field& fallback) {
  SegmentScan scan;
  scan.field = fallback;
  for (const auto& path : logs) {
    logcut::CutOptions co;
    co.commands = logcut::parse_command_list("DIRECT_FREE_YELLOW,DIRECT_FREE_BLUE,INDIRECT_FREE_YELLOW,INDIRECT_FREE_BLUE");
    co.until = logcut::parse_command_list("STOP,HALT");
    co.after_ns = 0;
    Collector sink(team, path, scan);
    logcut::Cutter cutter(co, sink);
    LogReader reader(path);
    LogRecord rec;
    logcut::Item item;
    std::uint64_t seq = 0;
    while (reader.next(rec)) {
      item.rec = std::move(rec);
      item.seq = seq++;
      cutter.push(item);
      rec = LogRecord{};
    }
    cutter.finish();
    if (reader.damaged()) warn("the log is damaged; the valid records around the damage were used", path);
  }
  return scan;
}

double median_position_error(const plan::DefenseSetup& d, const std::vector<const FitFrame*>& frames,
                             const Field& field) {
  std::vector<double> all;
  for (const FitFrame* f : frames) {
    auto e = match(f->defenders, predict(d, *f, field));
    all.insert(all.end(), e.begin(), e.end());
  }
  return median(all);
}

FitReport fit_defense(const SegmentScan& scan, const FitOptions& opt) {
  if (scan.segments.empty()) {
    if (!scan.team_seen) throw DataError("team '" + opt.team + "' never appears in the referee messages of the logs");
    throw DataError("no free kick defended by '" + opt.team + "' with vision frames in the logs (" +
                    std::to_string(scan.free_kicks_seen) + " free kicks of either team seen)");
  }
  const Field& field = scan.field;
  std::vector<const FitFrame*> train, test;
  for (std::size_t s = 0; s < scan.segments.size(); ++s)
    for (std::size_t i = 0; i < scan.segments[s].setup.size(); ++i) {
      bool held_out = scan.segments.size() > 1 ? (s % 2 == 1) : (i % 2 == 1);
      (held_out ? test : train).push_back(&scan.segments[s].setup[i]);
    }
  if (train.empty() || test.empty()) throw DataError("too few set-up frames to fit and test a model");

  // How many defenders the team fields, and whether one stands in its defence area.
  std::vector<double> counts;
  int in_area = 0;
  for (const FitFrame* f : train) {
    counts.push_back(static_cast<double>(f->defenders.size()));
    for (const Vec2& p : f->defenders)
      if (field.in_defense_area(p, -1, 0.05)) {
        ++in_area;
        break;
      }
  }
  const int n = static_cast<int>(std::lround(median(counts)));
  const bool goalie = in_area * 2 >= static_cast<int>(train.size());
  const int field_players = n - (goalie ? 1 : 0);

  auto small = subsample(train, static_cast<std::size_t>(opt.max_structure_frames));
  struct Cand {
    double err;
    plan::DefenseSetup d;
  };
  std::vector<Cand> cands;
  for (int nb = 0; nb <= std::min(3, field_players); ++nb)
    for (int nw = 0; nw <= std::min(4, field_players - nb); ++nw)
      for (int nm = 0; nm <= std::min(4, field_players - nb - nw); ++nm) {
        int nz = field_players - nb - nw - nm;
        plan::DefenseSetup d = structure(nb, nw, nm, nz, goalie, "dangerous");
        init_zonal(d, nz, small, field);
        double e = descend(d, small, field, 4);
        cands.push_back({e, d});
      }
  std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.err < b.err; });
  auto big = subsample(train, static_cast<std::size_t>(opt.max_fit_frames));
  // cands is never empty (the all-zonal structure is always tried), so start from its best.
  double best_err = std::numeric_limits<double>::infinity();
  plan::DefenseSetup best_d = cands.front().d;
  for (std::size_t c = 0; c < std::min<std::size_t>(2, cands.size()); ++c) {
    for (const char* rule : {"dangerous", "nearest"}) {
      plan::DefenseSetup d = cands[c].d;
      if (d.marking.count == 0 && std::string(rule) == "nearest") continue;
      d.marking.rule = rule;
      double e = descend(d, big, field, 8);
      if (e < best_err) {
        best_err = e;
        best_d = std::move(d);
      }
    }
  }

  FitReport rep;
  rep.model.name = opt.name;
  rep.model.rules = opt.rules;
  rep.model.style = "fitted: " + describe(best_d);
  rep.model.description = "Fitted by ssl-evaluate fit from " + std::to_string(scan.segments.size()) +
                          " free kicks defended by " + opt.team + ".";
  rep.model.basis = "logs";
  rep.model.defense = best_d;
  rep.structure = describe(best_d);
  fit_reaction(scan.segments, rep.model.defense.reaction, &rep.reaction_kicks);
  rep.train_median_error = median_position_error(best_d, train, field);
  rep.heldout_median_error = median_position_error(best_d, test, field);
  // Per-axis residual spread, as the model's per-kick jitter.
  rep.model.position_sigma = std::clamp(rep.train_median_error / std::sqrt(2.0 * std::log(2.0)), 0.0, 0.3);
  rep.segments = scan.segments.size();
  rep.train_frames = train.size();
  rep.heldout_frames = test.size();
  return rep;
}

}  // namespace sslkit::eval
