#include "core/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace sslkit {
namespace {
int g_forced = -1;  // -1: detect, 0: off, 1: on
}

void Progress::force(bool on) { g_forced = on ? 1 : 0; }

Progress::Progress(std::string label, std::uint64_t total, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      enabled_(g_forced == -1 ? isatty(STDERR_FILENO) == 1 : g_forced == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(std::uint64_t done) {
  done_ = done;
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(false);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (enabled_) draw(true);
}

void Progress::draw(bool final) {
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char line[256];
  if (total_ > 0) {
    double frac = static_cast<double>(done_) / static_cast<double>(total_);
    if (frac > 1) frac = 1;
    int filled = static_cast<int>(frac * 30);
    char bar[31];
    for (int i = 0; i < 30; ++i) bar[i] = i < filled ? '#' : '.';
    bar[30] = 0;
    std::snprintf(line, sizeof line, "\r%s [%s] %5.1f%% %.1fs", label_.c_str(), bar, frac * 100,
                  secs);
  } else {
    std::snprintf(line, sizeof line, "\r%s %llu %s %.1fs", label_.c_str(),
                  static_cast<unsigned long long>(done_), unit_.c_str(), secs);
  }
  std::fputs(line, stderr);
  if (final) std::fputs("\n", stderr);
  std::fflush(stderr);
}

}  // namespace sslkit
