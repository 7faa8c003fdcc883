// ssl-radio command in -> frame out latency over a pty (bar: p99 <= 1 ms).
//
// Starts the real ssl-radio with --out serial:<pty slave>, writes N RobotCommands envelopes
// (11 robots, JSON Lines) to its stdin at a fixed rate and measures, for each one, the time from
// just before the write() to the moment the pty master has read the radio packet carrying the
// new value (robot 0's vx is unique per command).
//
//   build/bench/radio_latency [N=1000] [input rate Hz=100] [rt priority=0] [json|pb|baseline] [path to ssl-radio]
//
// "baseline" replaces ssl-radio by cat(1) with its stdout on the pty and writes the ready-made
// serial frames: the same pipe -> process -> pty path with no work in between, i.e. the floor
// this machine's scheduler sets.
//
// With an rt priority > 0, ssl-radio runs with --realtime PRIO and this program switches itself
// to SCHED_FIFO too (so the measuring side is not the one delayed).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <string>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>
#include <vector>

#include "core/time.hpp"
#include "io/stream.hpp"
#include "radio/codec.hpp"
#include "radio/realtime.hpp"

using namespace sslkit::radio;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 1000;
  const double rate = argc > 2 ? std::atof(argv[2]) : 100.0;
  const int rt = argc > 3 ? std::atoi(argv[3]) : 0;
  const bool pb = argc > 4 && std::string(argv[4]) == "pb";
  const bool baseline = argc > 4 && std::string(argv[4]) == "baseline";
  const std::string tool = argc > 5 ? argv[5] : std::string(SSLKIT_TOOLS_DIR) + "/ssl-radio";
  int master = -1, slave = -1;
  char name[128];
  termios tio{};
  cfmakeraw(&tio);
  if (openpty(&master, &slave, name, &tio, nullptr) != 0) {
    std::perror("openpty");
    return 1;
  }
  int in[2];
  if (pipe(in) != 0) return 1;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(in[0], 0);
    close(in[0]);
    close(in[1]);
    if (baseline) {
      dup2(slave, 1);
      execlp("cat", "cat", static_cast<char*>(nullptr));
      _exit(127);
    }
    const std::string out = std::string("serial:") + name;
    const std::string prio = std::to_string(rt);
    if (rt > 0)
      execl(tool.c_str(), tool.c_str(), "--out", out.c_str(), "--rate", "60", "--timeout", "1000",
            "--realtime", prio.c_str(), static_cast<char*>(nullptr));
    else
      execl(tool.c_str(), tool.c_str(), "--out", out.c_str(), "--rate", "60", "--timeout", "1000",
            static_cast<char*>(nullptr));
    _exit(127);
  }
  close(in[0]);
  close(slave);
  if (rt > 0) {
    const std::string why = set_realtime_priority(rt);
    if (!why.empty()) std::fprintf(stderr, "radio_latency: no real-time scheduling: %s\n", why.c_str());
  }

  CobsReceiver rx;
  std::vector<double> lat;
  int missed = 0;
  const std::int64_t step = static_cast<std::int64_t>(1e9 / rate);
  std::int64_t next = sslkit::monotonic_ns() + 200'000'000;  // let the tool start
  for (int i = 0; i < n; ++i) {
    const std::int16_t vx = static_cast<std::int16_t>(1 + i % 30000);
    std::string line = "{\"commands\":{\"team\":\"BLUE\",\"commands\":[";
    for (int id = 0; id < 11; ++id) {
      char c[160];
      std::snprintf(c, sizeof c, "%s{\"id\":%d,\"vel_forward\":%.3f,\"vel_left\":0.1,\"vel_angular\":0.2}",
                    id ? "," : "", id, id == 0 ? vx / 1000.0 : 0.5);
      line += c;
    }
    line += "]}}\n";
    if (baseline) {  // the radio packet ssl-radio would write, already framed
      CommandFrame f;
      f.count = 3;
      f.last = false;
      for (int id = 0; id < 3; ++id) {
        f.robots[id].id = static_cast<std::uint8_t>(id);
        f.robots[id].vx = id == 0 ? vx : 500;
      }
      std::uint8_t raw[kCommandFrameSize], framed[kSerialFrameMax];
      encode_command(f, raw);
      const std::size_t k = serial_frame(raw, sizeof raw, framed, sizeof framed);
      line.assign(reinterpret_cast<const char*>(framed), k);
    } else if (pb) {  // the same envelope, length-delimited binary
      sslkit::Envelope env;
      if (!sslkit::envelope_from_json(line.substr(0, line.size() - 1), env)) return 1;
      const std::string body = env.SerializeAsString();
      line.clear();
      std::size_t v = body.size();
      do {
        line += static_cast<char>((v & 0x7F) | (v > 0x7F ? 0x80 : 0));
        v >>= 7;
      } while (v);
      line += body;
    }
    // Drain repeats until the next send time.
    while (sslkit::monotonic_ns() < next) {
      pollfd p{master, POLLIN, 0};
      if (poll(&p, 1, 1) > 0) {
        std::uint8_t b[1024];
        const ssize_t r = read(master, b, sizeof b);
        for (ssize_t k = 0; k < r; ++k) rx.push(b[k]);
      }
    }
    const std::int64_t t0 = sslkit::monotonic_ns();
    if (write(in[1], line.data(), line.size()) != static_cast<ssize_t>(line.size())) return 1;
    bool found = false;
    while (!found && sslkit::monotonic_ns() - t0 < 100'000'000) {
      pollfd p{master, POLLIN, 0};
      if (poll(&p, 1, 100) <= 0) continue;
      std::uint8_t b[1024];
      const ssize_t r = read(master, b, sizeof b);
      const std::int64_t t1 = sslkit::monotonic_ns();
      for (ssize_t k = 0; k < r; ++k) {
        if (rx.push(b[k]) != CobsReceiver::Event::Frame) continue;
        CommandFrame f;
        if (decode_command(rx.data(), rx.size(), f) != Status::Ok) continue;
        if (!found && f.count > 0 && f.robots[0].id == 0 && f.robots[0].vx == vx) {
          lat.push_back(static_cast<double>(t1 - t0) * 1e-3);
          found = true;
        }
      }
    }
    missed += !found;
    next = t0 + step;
  }
  close(in[1]);
  int st = 0;
  waitpid(pid, &st, 0);
  close(master);
  if (lat.empty()) {
    std::fprintf(stderr, "no frames seen\n");
    return 1;
  }
  std::sort(lat.begin(), lat.end());
  auto pct = [&](double p) { return lat[std::min(lat.size() - 1, static_cast<std::size_t>(p * static_cast<double>(lat.size())))]; };
  std::printf("commands %d, frames matched %zu, missed %d, input rate %.0f Hz, rt priority %d, %s\n", n,
              lat.size(), missed, rate, rt, baseline ? "baseline (cat)" : pb ? "pb" : "json");
  std::printf("latency [us]: min %.1f  p50 %.1f  p90 %.1f  p99 %.1f  max %.1f\n", lat.front(), pct(0.5), pct(0.9),
              pct(0.99), lat.back());
  std::printf("bar p99 <= 1000 us: %s\n", pct(0.99) <= 1000.0 ? "met" : "NOT met");
  return missed == 0 && WIFEXITED(st) && WEXITSTATUS(st) == 0 ? 0 : 1;
}
