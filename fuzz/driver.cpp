// Seeded mutation fuzzer for the targets in targets.cpp, built with the normal
// compiler so that `make test` fuzzes every reader briefly even without clang.
//
//   fuzz_driver TARGET [--seconds S] [--seed N] [--max-len N]
//   fuzz_driver --list
//   fuzz_driver --write-seeds DIR        (one subdirectory per target, for libFuzzer)
//
// Fails (exit 1) on a crash (the input is saved to fuzz-crash-TARGET.bin), on an
// input that takes longer than 2 s (a hang), or when memory exceeds the address
// space limit (1 GiB: any unbounded allocation trips it).
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <new>
#include <string>

#include "core/rng.hpp"
#include "targets.hpp"

namespace {

using sslkit::Rng;
using sslkit::fuzz::TargetInfo;

// The input being run, for the crash handler (async-signal-safe write only).
const std::string* g_current = nullptr;
char g_crash_path[256] = "fuzz-crash.bin";

void on_fatal(int sig) {
  if (g_current) {
    int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ssize_t w = ::write(fd, g_current->data(), g_current->size());
      (void)w;
      ::close(fd);
    }
    const char msg[] = "fuzz_driver: crash; input saved\n";
    ssize_t w = ::write(2, msg, sizeof msg - 1);
    (void)w;
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// One random edit, the classic set: flips, interesting bytes, inserts, deletes,
// duplicated ranges, splices from another seed, truncation.
void mutate(std::string& s, const std::vector<std::string>& seeds, Rng& rng, std::size_t max_len) {
  static const unsigned char kInteresting[] = {0x00, 0x01, 0x7f, 0x80, 0xff, 0xfe, 0x0a, 0x7b, 0x22, 0x1f, 0x8b};
  switch (rng.below(9)) {
    case 0:  // bit flip
      if (!s.empty()) s[rng.below(s.size())] ^= static_cast<char>(1u << rng.below(8));
      break;
    case 1:  // random byte
      if (!s.empty()) s[rng.below(s.size())] = static_cast<char>(rng.below(256));
      break;
    case 2:  // interesting byte
      if (!s.empty()) s[rng.below(s.size())] = static_cast<char>(kInteresting[rng.below(sizeof kInteresting)]);
      break;
    case 3: {  // insert random bytes
      std::size_t n = 1 + rng.below(16);
      std::string ins;
      for (std::size_t i = 0; i < n; ++i) ins.push_back(static_cast<char>(rng.below(256)));
      s.insert(rng.below(s.size() + 1), ins);
      break;
    }
    case 4:  // delete a range
      if (!s.empty()) {
        std::size_t at = rng.below(s.size());
        s.erase(at, 1 + rng.below(std::min<std::size_t>(32, s.size() - at)));
      }
      break;
    case 5:  // duplicate a range
      if (!s.empty()) {
        std::size_t at = rng.below(s.size());
        std::size_t n = 1 + rng.below(std::min<std::size_t>(64, s.size() - at));
        s.insert(rng.below(s.size() + 1), s.substr(at, n));
      }
      break;
    case 6: {  // splice with another seed
      const std::string& o = seeds[rng.below(seeds.size())];
      if (!o.empty()) {
        std::size_t cut = rng.below(s.size() + 1);
        s = s.substr(0, cut) + o.substr(rng.below(o.size()));
      }
      break;
    }
    case 7:  // truncate
      if (!s.empty()) s.resize(rng.below(s.size()));
      break;
    case 8:  // overwrite 4 bytes with a big-endian extreme (length and size fields)
      if (s.size() >= 4) {
        static const std::uint32_t kVals[] = {0, 1, 0x7fffffff, 0x80000000, 0xffffffff, 0x01000000, 16, 15};
        std::uint32_t v = kVals[rng.below(8)];
        std::size_t at = rng.below(s.size() - 3);
        for (int i = 0; i < 4; ++i) s[at + static_cast<std::size_t>(i)] = static_cast<char>(v >> (24 - 8 * i));
      }
      break;
  }
  if (s.size() > max_len) s.resize(max_len);
}

int write_seeds(const std::string& dir) {
  ::mkdir(dir.c_str(), 0755);
  for (const auto& t : sslkit::fuzz::targets()) {
    std::string sub = dir + "/" + t.name;
    ::mkdir(sub.c_str(), 0755);
    int i = 0;
    for (const auto& s : t.seeds()) {
      std::ofstream f(sub + "/seed-" + std::to_string(i++), std::ios::binary);
      f << s;
    }
  }
  return 0;
}

int usage() {
  std::fprintf(stderr,
               "usage: fuzz_driver TARGET [--seconds S] [--seed N] [--max-len N]\n"
               "       fuzz_driver --list | --write-seeds DIR\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  std::string target = argv[1];
  if (target == "--list") {
    for (const auto& t : sslkit::fuzz::targets()) std::printf("%s\n", t.name);
    return 0;
  }
  if (target == "--write-seeds") return argc < 3 ? usage() : write_seeds(argv[2]);
  double seconds = 2.0;
  std::uint64_t seed = 1;
  std::size_t max_len = 1 << 16;
  for (int i = 2; i + 1 < argc; i += 2) {
    std::string k = argv[i];
    if (k == "--seconds") seconds = std::atof(argv[i + 1]);
    else if (k == "--seed") seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (k == "--max-len") max_len = std::strtoull(argv[i + 1], nullptr, 10);
    else return usage();
  }
  const TargetInfo* t = sslkit::fuzz::find_target(target);
  if (!t) {
    std::fprintf(stderr, "fuzz_driver: unknown target '%s' (--list shows them)\n", target.c_str());
    return 2;
  }
  std::snprintf(g_crash_path, sizeof g_crash_path, "fuzz-crash-%s.bin", t->name);
  for (int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, on_fatal);
  // Any unbounded allocation hits this limit and fails the run (std::bad_alloc).
  rlimit lim{1ull << 30, 1ull << 30};
  setrlimit(RLIMIT_AS, &lim);

  std::vector<std::string> seeds = t->seeds();
  seeds.emplace_back();  // the empty input
  Rng rng(seed);
  using clock = std::chrono::steady_clock;
  auto end = clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(seconds));
  std::uint64_t runs = 0;
  double slowest = 0;
  std::string input;
  try {
    // Every seed as it is first, then mutants until the time is up.
    for (std::size_t i = 0;; ++i) {
      if (i < seeds.size()) {
        input = seeds[i];
      } else {
        if (clock::now() >= end) break;
        input = seeds[rng.below(seeds.size())];
        std::uint64_t edits = 1 + rng.below(4);
        for (std::uint64_t k = 0; k < edits; ++k) mutate(input, seeds, rng, max_len);
      }
      g_current = &input;
      auto t0 = clock::now();
      t->fn(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
      double dt = std::chrono::duration<double>(clock::now() - t0).count();
      g_current = nullptr;
      slowest = std::max(slowest, dt);
      if (dt > 2.0) {
        std::ofstream(std::string("fuzz-slow-") + t->name + ".bin", std::ios::binary) << input;
        std::fprintf(stderr, "fuzz_driver: %s: an input took %.1f s (hang?); saved to fuzz-slow-%s.bin\n", t->name, dt,
                     t->name);
        return 1;
      }
      ++runs;
    }
  } catch (const std::bad_alloc&) {
    std::ofstream(std::string("fuzz-oom-") + t->name + ".bin", std::ios::binary) << input;
    std::fprintf(stderr, "fuzz_driver: %s: allocation beyond the 1 GiB limit; input saved to fuzz-oom-%s.bin\n",
                 t->name, t->name);
    return 1;
  } catch (const std::exception& e) {
    std::ofstream(std::string("fuzz-crash-") + t->name + ".bin", std::ios::binary) << input;
    std::fprintf(stderr, "fuzz_driver: %s: uncaught exception: %s\n", t->name, e.what());
    return 1;
  }
  std::printf("fuzz_driver: %s: %llu inputs (seed %llu, %zu seeds), slowest %.3f s, no failure\n", t->name,
              static_cast<unsigned long long>(runs), static_cast<unsigned long long>(seed), seeds.size(), slowest);
  return 0;
}
