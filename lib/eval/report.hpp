#pragma once
// The evaluation report: per opponent and policy, every kick's outcome, its
// restart position and (if a shot was taken) the shot origin; the summary
// (kicks, goals, rate, Wilson 95 % interval, outcome split) is derived from
// those records, so sharded reports merge into exactly the unsharded one.
//
// The report holds nothing that depends on the machine or the clock (no wall
// time, no thread count): the same configuration and seed give the same bytes.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/outcome.hpp"
#include "eval/stats.hpp"
#include "geom/vec.hpp"

namespace sslkit::eval {

// One free kick. Positions are in the attack frame: we attack the goal at +x [m].
struct KickRecord {
  std::uint32_t index = 0;  // kick index within its (opponent, policy) cell
  Outcome outcome = Outcome::kTimeout;
  std::string zone;         // restart zone name ("corner", "side", ...)
  Vec2 restart = Vec2::Zero();       // ball position at the restart [m]
  std::optional<Vec2> shot_origin;   // where the shot at goal was kicked from [m]
  bool operator==(const KickRecord&) const = default;
  // Positions are kept to the millimetre (as in the JSON file), so a report in
  // memory and the same report read back are equal. The runner calls this.
  void quantize();
};

// All kicks of one policy against one opponent, sorted by index.
struct Cell {
  std::string opponent;
  std::string policy;
  std::vector<KickRecord> kicks;
  OutcomeCounts counts() const;
};

// Which shards of a split batch a report holds: shard K of N holds the kick
// indices i with i % N == K - 1. An unsharded (or completely merged) report is 1/1.
struct Coverage {
  std::uint32_t count = 1;
  std::vector<std::uint32_t> present = {1};  // sorted, 1-based
  bool complete() const { return present.size() == count; }
  bool operator==(const Coverage&) const = default;
};

struct Report {
  static constexpr int kFormatVersion = 1;
  // Everything that determines the results (seed, kicks, mode, rules, restart
  // distribution, opponents with content hashes, policies, initial actions).
  nlohmann::json config = nlohmann::json::object();
  Coverage coverage;
  std::vector<Cell> cells;  // opponent-major, then policy, in the configured order

  const Cell* find(const std::string& opponent, const std::string& policy) const;
  std::vector<std::string> opponents() const;  // in order of first appearance
  std::vector<std::string> policies() const;
};

// Shard "K/N" (1 <= K <= N); UsageError otherwise.
struct Shard {
  std::uint32_t index = 1;  // K, 1-based
  std::uint32_t count = 1;  // N
  static Shard parse(const std::string& text);
  bool holds(std::uint32_t kick_index) const { return kick_index % count == index - 1; }
};

// ---- JSON ----
nlohmann::json to_json(const Report& r);
// Validates everything (types, ranges, summary == records); DataError naming
// `where` (a file name) and the field otherwise.
Report report_from_json(const nlohmann::json& j, const std::string& where);
// Deterministic text: 1-space indented JSON, keys in a fixed order, newline at the end.
std::string report_json_text(const Report& r);
Report read_report_file(const std::string& path);

// ---- merge ----
// Merges shard reports of the same configuration. Errors (DataError) on a
// configuration mismatch, different shard counts, a shard present twice or a
// kick index present twice. A merge covering every shard is 1/1.
Report merge_reports(const std::vector<Report>& parts, const std::vector<std::string>& names);

// ---- text writers (deterministic) ----
std::string format_table(const Report& r);     // the stdout table
std::string format_markdown(const Report& r);  // --md
std::string format_svg(const Report& r);       // --svg: rates with intervals + shot origins

// ---- CI thresholds ----
// "RATE", "POLICY=RATE" or "POLICY@OPPONENT=RATE"; RATE as a fraction (0.2) or
// percent (20%). A threshold applies to every matching cell's goal rate.
struct MinRate {
  std::string policy;    // empty: every policy
  std::string opponent;  // empty: every opponent
  double rate = 0;       // [1]
  static MinRate parse(const std::string& text);
};
// One line per failing cell ("planner vs zonal: 12.0 % < 15.0 %"); empty when all pass.
std::vector<std::string> check_min_rates(const Report& r, const std::vector<MinRate>& limits);

// Writes `text` to `path` atomically (temp file in the same directory + rename).
void write_text_atomic(const std::string& path, const std::string& text);

}  // namespace sslkit::eval
