#include "eval/learn_common.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/diag.hpp"
#include "core/error.hpp"
#include "eval/report.hpp"

namespace sslkit::eval::learn {

KickResult CountingSimulator::play(const KickSetup& k) {
  KickResult r = inner_->play(k);
  count_->fetch_add(1, std::memory_order_relaxed);
  return r;
}

SimulatorFactory counted(const SimulatorFactory& inner, std::atomic<std::uint64_t>* count) {
  return [inner, count] { return std::unique_ptr<KickSimulator>(new CountingSimulator(inner(), count)); };
}

ProgressMonitor::ProgressMonitor(bool on, std::uint64_t total, const std::atomic<std::uint64_t>* count,
                                 const std::string& label) {
  if (!on) return;
  progress_.emplace(label, total, "kicks");
  thread_ = std::thread([this, count] {
    while (!stop_.load()) {
      progress_->update(count->load());
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    progress_->update(count->load());
  });
}

ProgressMonitor::~ProgressMonitor() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

Paired paired(const Cell& base, const Cell& cand, const std::function<bool(std::size_t)>& only) {
  if (cand.kicks.size() != base.kicks.size()) throw Error("internal: unpaired cells for " + base.opponent);
  Paired p;
  for (std::size_t i = 0; i < cand.kicks.size(); ++i) {
    if (cand.kicks[i].index != base.kicks[i].index) throw Error("internal: unpaired kicks for " + base.opponent);
    if (only && !only(i)) continue;
    bool g1 = cand.kicks[i].outcome == Outcome::kGoal, g0 = base.kicks[i].outcome == Outcome::kGoal;
    p.wins += g1 && !g0;
    p.losses += g0 && !g1;
  }
  return p;
}

std::string pct(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", 100 * x);
  return b;
}

std::string pval(double p) {
  char b[32];
  if (p < 1e-4)
    std::snprintf(b, sizeof b, "%.1e", p);
  else
    std::snprintf(b, sizeof b, "%.4f", p);
  return b;
}

std::string signed_points(double gain) {
  std::string s = gain >= 0 ? "+" : "";
  return s += pct(gain);
}

std::string rate_text(const OutcomeCounts& c) {
  Interval w = c.goal_interval();
  return pct(c.rate()) + " % [" + pct(w.lo) + ", " + pct(w.hi) + "] (" + std::to_string(c.goals()) + "/" +
         std::to_string(c.total()) + ")";
}

std::string model_hash(const nlohmann::json& config, const std::string& opponent) {
  for (const auto& e : config.value("opponents", nlohmann::json::array()))
    if (e.value("name", "") == opponent) return e.value("hash", "");
  return "";
}

std::string opponent_file_text(const std::string& opponent, const std::string& description, const std::string& key,
                               const nlohmann::ordered_json& value) {
  nlohmann::ordered_json j;
  j["name"] = opponent;
  j["description"] = description;
  j[key] = value;
  return j.dump(2) + "\n";
}

std::string file_name(const std::string& opponent) {
  std::string s;
  for (char ch : opponent) {
    bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '-' ||
              ch == '_' || ch == '.';
    s += ok ? ch : '_';
  }
  if (s.empty() || s[0] == '.') s = "_" + s;
  return s + ".json";
}

std::string write_or_remove(const std::string& dir, const std::string& opponent, const std::optional<std::string>& text,
                            const std::string& mark, const std::string& learner) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw Error("cannot create the output directory: " + ec.message(), dir);
  const std::string path = (fs::path(dir) / file_name(opponent)).string();
  if (text) {
    write_text_atomic(path, *text);
    return path;
  }
  if (!fs::exists(path, ec)) return "";
  // A file of ours from an earlier run would still act on the planner: remove it. Any other
  // file is the user's.
  bool ours = false;
  try {
    std::ifstream in(path);
    nlohmann::json j = nlohmann::json::parse(in);
    ours = j.is_object() && j.value("description", std::string()).rfind(mark, 0) == 0;
  } catch (const std::exception&) {
    ours = false;
  }
  if (ours) {
    fs::remove(path, ec);
    if (ec) throw Error("cannot remove the stale learned file: " + ec.message(), path);
    note("removed " + path + " (learned earlier; no gain now)");
  } else {
    warn("left in place although nothing was learned for '" + opponent + "' (not written by " + learner + ")", path);
  }
  return "";
}

}  // namespace sslkit::eval::learn
