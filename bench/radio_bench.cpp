// ssl-radio: cost of one send cycle for 11 robots (bar: <= 20 us encode + send), per transport,
// and of the decoders the firmware runs.
//
//   build/bench/bench_radio --benchmark_min_time=0.5s
#include <benchmark/benchmark.h>

#include <arpa/inet.h>
#include <atomic>
#include <cstdint>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <termios.h>
#include <thread>
#include <unistd.h>

#include "grSim_Packet.pb.h"
#include "io/endpoint.hpp"
#include "io/stream.hpp"
#include "io/udp.hpp"
#include "radio/codec.hpp"
#include "radio/sender.hpp"
#include "radio/transport.hpp"
#include "ssl_simulation_robot_control.pb.h"
#include "sslkit.pb.h"

namespace {

using namespace sslkit::radio;

constexpr std::int64_t kPeriod = 16'666'667;  // 60 Hz [ns]

// A sender with 11 robots, fed a fresh command for every robot before every cycle (the worst
// case: the planner updates everything each frame).
struct Feed {
  Sender sender{SenderConfig{}};
  sslkit::RobotCommands msg;
  std::int64_t t = 0;
  Feed() {
    for (unsigned id = 0; id < 11; ++id) {
      auto* c = msg.add_commands();
      c->set_id(id);
      c->set_vel_forward(0.1f * static_cast<float>(id));
      c->set_vel_left(-0.2f);
      c->set_vel_angular(1.0f);
      c->set_kick(sslkit::KICK_CHIP);
      c->set_kick_speed(3.0f);
      c->set_dribbler(0.5f);
    }
  }
  const Cycle& next() {
    t += kPeriod;
    msg.mutable_commands(static_cast<int>(t / kPeriod % 11))->set_vel_forward(static_cast<float>(t % 1000) * 1e-3f);
    sender.update(msg, t);
    return *sender.poll(t);
  }
};

// A raw pty pair standing in for the base-station link; false if none is available.
bool open_raw_pty(int& master, int& slave) {
  termios tio{};
  cfmakeraw(&tio);
  return openpty(&master, &slave, nullptr, &tio, nullptr) == 0;
}

// Reads what the tool wrote to the pty (up to `want` bytes or a 100 ms lull), as a base
// station that keeps up would; called outside the timed region.
void drain_pty(int master, std::size_t want) {
  char b[4096];
  std::size_t got = 0;
  while (got < want) {
    pollfd p{master, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) break;
    const ssize_t r = ::read(master, b, sizeof b);
    if (r <= 0) break;
    got += static_cast<std::size_t>(r);
  }
}

// Update + cycle + 4 radio packets + COBS serial framing, no I/O.
void BM_Radio_EncodeCycle11(benchmark::State& state) {
  Feed feed;
  std::uint8_t buf[kMaxPacketsPerCycle * kSerialFrameMax];
  for (auto _ : state) {
    const Cycle& c = feed.next();
    benchmark::DoNotOptimize(SerialTransport::frame_cycle(c, buf, sizeof buf));
  }
  state.SetItemsProcessed(state.iterations() * 11);
}
BENCHMARK(BM_Radio_EncodeCycle11);

// The same plus the write() to a pty (the base station link). The master is drained outside
// the timed region after every cycle, as a base station keeps up with 60-200 Hz.
void BM_Radio_EncodeSendSerialPty11(benchmark::State& state) {
  int master = -1, slave = -1;
  if (!open_raw_pty(master, slave)) {
    state.SkipWithError("openpty failed");
    return;
  }
  {
    SerialTransport t(slave, "pty");
    Feed feed;
    std::uint8_t expect[kMaxPacketsPerCycle * kSerialFrameMax];
    const std::size_t per_cycle = SerialTransport::frame_cycle(feed.next(), expect, sizeof expect);
    for (auto _ : state) {
      t.send(feed.next());
      state.PauseTiming();
      drain_pty(master, per_cycle);
      state.ResumeTiming();
    }
    state.counters["dropped"] = static_cast<double>(t.tx_dropped());
  }
  ::close(master);
  state.SetItemsProcessed(state.iterations() * 11);
}
BENCHMARK(BM_Radio_EncodeSendSerialPty11);

// The tool's own share of "command in -> frame out": parse one envelope (pb:0 JSON Lines,
// pb:1 binary) with 11
// robots, update the sender, build the cycle, frame it and write it to the pty. What the
// end-to-end figure (radio_latency) adds on top is the kernel's pipe/pty wake-ups.
void BM_Radio_CommandToPty11(benchmark::State& state) {
  int master = -1, slave = -1;
  if (!open_raw_pty(master, slave)) {
    state.SkipWithError("openpty failed");
    return;
  }
  std::string line = "{\"commands\":{\"team\":\"BLUE\",\"commands\":[";
  for (int id = 0; id < 11; ++id)
    line += std::string(id ? "," : "") + "{\"id\":" + std::to_string(id) +
            ",\"vel_forward\":0.5,\"vel_left\":0.1,\"vel_angular\":0.2,\"kick\":\"KICK_FLAT\",\"kick_speed\":3.0}";
  line += "]}}";
  const bool binary = state.range(0) == 1;
  std::string pb;
  {
    sslkit::Envelope e;
    sslkit::envelope_from_json(line, e);
    pb = e.SerializeAsString();
  }
  {
    SerialTransport t(slave, "pty");
    Sender sender{SenderConfig{}};
    sslkit::Envelope env;
    std::int64_t now = 0;
    for (auto _ : state) {
      if (binary ? !env.ParseFromString(pb) : !sslkit::envelope_from_json(line, env)) {
        state.SkipWithError("bad json");
        break;
      }
      now += kPeriod;
      sender.update(env.commands(), now);
      t.send(*sender.poll(now));
      state.PauseTiming();
      drain_pty(master, 4 * kSerialFrameMax);
      state.ResumeTiming();
    }
  }
  ::close(master);
}
BENCHMARK(BM_Radio_CommandToPty11)->Arg(0)->Arg(1)->ArgName("pb");

// UDP sink on loopback, drained by a thread.
struct UdpSink {
  int fd = -1;
  std::uint16_t port = 0;
  std::atomic<bool> done{false};
  std::thread drain;
  UdpSink() {
    fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
    drain = std::thread([this] {
      char b[65536];
      while (!done) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 10) > 0) (void)!::recv(fd, b, sizeof b, 0);
      }
    });
  }
  ~UdpSink() {
    done = true;
    drain.join();
    ::close(fd);
  }
};

void BM_Radio_EncodeSendGrsim11(benchmark::State& state) {
  UdpSink sink;
  TransportOptions opts;
  opts.status_port = 0;
  auto t = open_transport("grsim://127.0.0.1:" + std::to_string(sink.port), opts);
  Feed feed;
  for (auto _ : state) t->send(feed.next());
  state.counters["dropped"] = static_cast<double>(t->tx_dropped());
  state.SetItemsProcessed(state.iterations() * 11);
}
BENCHMARK(BM_Radio_EncodeSendGrsim11);

void BM_Radio_EncodeSendSimctl11(benchmark::State& state) {
  UdpSink sink;
  auto t = open_transport("simctl://127.0.0.1:" + std::to_string(sink.port), {});
  Feed feed;
  for (auto _ : state) t->send(feed.next());
  state.counters["dropped"] = static_cast<double>(t->tx_dropped());
  state.SetItemsProcessed(state.iterations() * 11);
}
BENCHMARK(BM_Radio_EncodeSendSimctl11);

// Firmware side: feed a cycle's serial bytes through the COBS receiver and decode the packets.
void BM_Radio_ReceiveDecodeCycle11(benchmark::State& state) {
  Feed feed;
  std::uint8_t buf[kMaxPacketsPerCycle * kSerialFrameMax];
  const std::size_t n = SerialTransport::frame_cycle(feed.next(), buf, sizeof buf);
  CobsReceiver rx;
  CommandFrame f;
  for (auto _ : state) {
    int ok = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (rx.push(buf[i]) == CobsReceiver::Event::Frame) ok += decode_command(rx.data(), rx.size(), f) == Status::Ok;
    benchmark::DoNotOptimize(ok);
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_Radio_ReceiveDecodeCycle11);

}  // namespace
