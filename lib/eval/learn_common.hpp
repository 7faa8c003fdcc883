#pragma once
// What the offline learners (learn-initial, learn-routines) share: a progress bar over all
// their batches, the paired comparison of two cells played on the same kicks, and how rates
// and p-values are printed in their tables and in the descriptions of the files they write.
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/progress.hpp"
#include "eval/runner.hpp"

namespace sslkit::eval::learn {

// Counts the kicks every simulator of a learner has played (one bar over all batches; the
// runner's own bar would restart with each batch).
class CountingSimulator : public KickSimulator {
 public:
  CountingSimulator(std::unique_ptr<KickSimulator> inner, std::atomic<std::uint64_t>* count)
      : inner_(std::move(inner)), count_(count) {}
  KickResult play(const KickSetup& k) override;

 private:
  std::unique_ptr<KickSimulator> inner_;
  std::atomic<std::uint64_t>* count_;
};
// The factory's simulators, counted into `count`.
SimulatorFactory counted(const SimulatorFactory& inner, std::atomic<std::uint64_t>* count);

// Draws a learner's progress from a helper thread while the batches run; joins on scope exit
// (also when a batch throws).
class ProgressMonitor {
 public:
  ProgressMonitor(bool on, std::uint64_t total, const std::atomic<std::uint64_t>* count, const std::string& label);
  ~ProgressMonitor();
  ProgressMonitor(const ProgressMonitor&) = delete;
  ProgressMonitor& operator=(const ProgressMonitor&) = delete;

 private:
  std::optional<Progress> progress_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Kicks of `cand` that scored where `base` did not (wins) and the reverse (losses). The cells
// must hold the same kick indices (Error otherwise); `only`, if set, keeps kick i where only(i).
struct Paired {
  std::uint64_t wins = 0, losses = 0;
};
Paired paired(const Cell& base, const Cell& cand, const std::function<bool(std::size_t)>& only = {});

std::string pct(double x);               // 0.2 -> "20.0"
std::string pval(double p);              // "0.0123", "3.1e-05"
std::string signed_points(double gain);  // 0.02 -> "+2.0"
std::string rate_text(const OutcomeCounts& c);  // "20.0 % [15.0, 26.1] (40/200)"

}  // namespace sslkit::eval::learn

namespace sslkit::eval::learn {

// The model hash of `opponent` in a batch configuration echo ("" if absent).
std::string model_hash(const nlohmann::json& config, const std::string& opponent);
// A learned opponent file: {"name", "description", key: value}, 2-space indented, newline at the end.
std::string opponent_file_text(const std::string& opponent, const std::string& description, const std::string& key,
                               const nlohmann::ordered_json& value);

// OPPONENT.json with the name made file-safe.
std::string file_name(const std::string& opponent);
// Writes DIR/file_name(opponent) atomically when `text` is set and returns its path. Without
// text an older file there whose description starts with `mark` (this learner's) is removed,
// so the directory never holds a stale finding; any other file is left and warned about
// (`learner` names the subcommand). Creates the directory if needed. Returns "" if nothing
// was written.
std::string write_or_remove(const std::string& dir, const std::string& opponent, const std::optional<std::string>& text,
                            const std::string& mark, const std::string& learner);


// write_or_remove for every opponent of a learner's result (anything with `opponents`, each
// with `opponent`, `chosen` and `file`); `text(result, opponent)` is the file of a chosen one.
template <class Result, class Text>
void write_files(Result& r, const std::string& dir, const Text& text, const std::string& mark,
                 const std::string& learner) {
  for (auto& o : r.opponents)
    o.file = write_or_remove(dir, o.opponent, o.chosen ? std::optional<std::string>(text(r, o)) : std::nullopt, mark,
                             learner);
}

}  // namespace sslkit::eval::learn
