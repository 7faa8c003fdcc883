#pragma once
// Progress on stderr, drawn only when stderr is a terminal (or when forced),
// at most 10 times a second.
#include <chrono>
#include <cstdint>
#include <string>

namespace sslkit {

class Progress {
 public:
  // total == 0: unknown size, shows a count instead of a bar.
  Progress(std::string label, std::uint64_t total, std::string unit = "");
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(std::uint64_t done);
  void finish();
  bool enabled() const { return enabled_; }

  // Override terminal detection (tests, --progress / --no-progress).
  static void force(bool on);

 private:
  void draw(bool final);
  std::string label_;
  std::string unit_;
  std::uint64_t total_;
  std::uint64_t done_ = 0;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace sslkit
