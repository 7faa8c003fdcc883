// ssl-radio end to end: the real binary against a pty standing in for the base station, and
// against UDP receivers in the test standing in for grSim and a simulation-protocol simulator.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <pty.h>
#include <string>
#include <sys/socket.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>
#include <vector>

#include "core/error.hpp"
#include "core/time.hpp"
#include "grSim_Packet.pb.h"
#include "grSim_Robotstatus.pb.h"
#include "io/stream.hpp"
#include "radio/codec.hpp"
#include "radio/runner.hpp"
#include "radio/transport.hpp"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"
#include "sslkit.pb.h"

namespace sslkit::radio {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// A running ssl-radio with its stdin open (commands) and stdout read as feedback lines.
class Radio {
 public:
  explicit Radio(const std::vector<std::string>& args) {
    int in[2], out[2], err[2];
    EXPECT_EQ(::pipe(in), 0);
    EXPECT_EQ(::pipe(out), 0);
    EXPECT_EQ(::pipe(err), 0);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(in[0], 0);
      ::dup2(out[1], 1);
      ::dup2(err[1], 2);
      for (int fd : {in[0], in[1], out[0], out[1], err[0], err[1]}) ::close(fd);
      std::vector<std::string> all{std::string(SSLKIT_TOOLS_DIR) + "/ssl-radio"};
      all.insert(all.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (auto& a : all) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(in[0]);
    ::close(out[1]);
    ::close(err[1]);
    stdin_ = in[1];
    stdout_ = out[0];
    stderr_ = err[0];
    ::fcntl(stdout_, F_SETFL, O_NONBLOCK);
    ::fcntl(stderr_, F_SETFL, O_NONBLOCK);
  }
  ~Radio() {
    if (pid_ > 0 && status_ < 0) {
      ::kill(pid_, SIGKILL);
      wait();
    }
    for (int fd : {stdin_, stdout_, stderr_})
      if (fd >= 0) ::close(fd);
  }
  void send_line(const std::string& json) {
    const std::string line = json + "\n";
    ASSERT_EQ(::write(stdin_, line.data(), line.size()), static_cast<ssize_t>(line.size()));
  }
  void close_stdin() {
    ::close(stdin_);
    stdin_ = -1;
  }
  void signal(int sig) { ::kill(pid_, sig); }
  int wait() {
    int st = 0;
    for (int i = 0; i < 500; ++i) {  // up to 5 s
      const pid_t r = ::waitpid(pid_, &st, WNOHANG);
      if (r == pid_) {
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        drain();
        return status_;
      }
      drain();
      ::usleep(10'000);
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &st, 0);
    status_ = 999;
    return status_;
  }
  // Feedback envelopes printed so far.
  std::vector<sslkit::Envelope> feedback() {
    drain();
    std::vector<sslkit::Envelope> out;
    std::size_t pos = 0;
    while (true) {
      const std::size_t nl = out_.find('\n', pos);
      if (nl == std::string::npos) break;
      sslkit::Envelope env;
      std::string error;
      EXPECT_TRUE(sslkit::envelope_from_json(out_.substr(pos, nl - pos), env, &error)) << error;
      out.push_back(env);
      pos = nl + 1;
    }
    return out;
  }
  const std::string& err() {
    drain();
    return err_;
  }

 private:
  void drain() {
    char buf[4096];
    ssize_t n;
    while ((n = ::read(stdout_, buf, sizeof buf)) > 0) out_.append(buf, static_cast<std::size_t>(n));
    while ((n = ::read(stderr_, buf, sizeof buf)) > 0) err_.append(buf, static_cast<std::size_t>(n));
  }
  pid_t pid_ = -1;
  int status_ = -1;
  int stdin_ = -1, stdout_ = -1, stderr_ = -1;
  std::string out_, err_;
};

std::string command_json(unsigned id, float vx, const char* team = "BLUE") {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "{\"commands\":{\"team\":\"%s\",\"commands\":[{\"id\":%u,\"vel_forward\":%.3f,"
                "\"vel_left\":0.25,\"vel_angular\":-1.5,\"kick\":\"KICK_FLAT\",\"kick_speed\":4.0,"
                "\"dribbler\":1.0}]}}",
                team, id, static_cast<double>(vx));
  return buf;
}

// The base station's end of a pty pair.
class BaseStation {
 public:
  BaseStation() {
    termios tio{};
    cfmakeraw(&tio);
    EXPECT_EQ(::openpty(&master_, &slave_, name_, &tio, nullptr), 0);
  }
  ~BaseStation() {
    ::close(master_);
    ::close(slave_);
  }
  std::string device() const { return name_; }
  // Reads command packets until pred(frame) is true or timeout; returns all packets seen.
  template <class Pred>
  std::vector<CommandFrame> read_until(Pred pred, int timeout_ms = 3000) {
    std::vector<CommandFrame> seen;
    const std::int64_t end = monotonic_ns() + timeout_ms * kMs;
    while (monotonic_ns() < end) {
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 20) <= 0) continue;
      std::uint8_t buf[512];
      const ssize_t n = ::read(master_, buf, sizeof buf);
      for (ssize_t i = 0; i < n; ++i) {
        if (rx_.push(buf[i]) != CobsReceiver::Event::Frame) continue;
        CommandFrame f;
        EXPECT_EQ(decode_command(rx_.data(), rx_.size(), f), Status::Ok);
        seen.push_back(f);
        last_rx_ns_ = monotonic_ns();
        if (pred(f)) return seen;
      }
    }
    ADD_FAILURE() << "timeout waiting for a frame";
    return seen;
  }
  void reply(const Feedback& fb) {
    std::uint8_t raw[kFeedbackFrameSize], framed[kSerialFrameMax];
    ASSERT_EQ(encode_feedback(fb, raw), kFeedbackFrameSize);
    const std::size_t n = serial_frame(raw, sizeof raw, framed, sizeof framed);
    ASSERT_EQ(::write(master_, framed, n), static_cast<ssize_t>(n));
  }
  void write_raw(const std::vector<std::uint8_t>& b) { ASSERT_EQ(::write(master_, b.data(), b.size()), static_cast<ssize_t>(b.size())); }
  std::int64_t last_rx_ns() const { return last_rx_ns_; }

 private:
  int master_ = -1, slave_ = -1;
  char name_[128] = {};
  CobsReceiver rx_;
  std::int64_t last_rx_ns_ = 0;
};

bool has_flag(const CommandFrame& f, std::uint8_t flag) {
  for (std::size_t i = 0; i < f.count; ++i)
    if (f.robots[i].flags & flag) return true;
  return false;
}

TEST(RadioE2E, SerialOverPtyCommandsFeedbackTimeoutAndStopOnEof) {
  BaseStation base;
  Radio radio({"--out", "serial:" + base.device(), "--rate", "100", "--timeout", "100", "--stats"});
  radio.send_line(command_json(5, 1.25f));
  // The command arrives with the radio scaling.
  auto frames = base.read_until([](const CommandFrame& f) { return f.count == 1 && f.robots[0].vx == 1250; });
  ASSERT_FALSE(frames.empty());
  const CommandFrame f = frames.back();
  EXPECT_FALSE(f.yellow);
  EXPECT_EQ(f.robots[0].id, 5);
  EXPECT_EQ(f.robots[0].vy, 250);
  EXPECT_EQ(f.robots[0].omega, -1500);
  EXPECT_EQ(f.robots[0].kick_mode, KickMode::Flat);
  EXPECT_EQ(f.robots[0].trigger, Trigger::OnBarrier);
  EXPECT_EQ(f.robots[0].kick_speed, 80);
  EXPECT_EQ(f.robots[0].dribbler, kDribblerMax);
  EXPECT_EQ(f.robots[0].flags, kFlagFeedback);

  // The robot answers (after some line noise): feedback appears on stdout with the latency.
  base.write_raw({0x42, 0x00, 0x17});
  Feedback fb;
  fb.id = 5;
  fb.last_seq = f.seq;
  fb.battery = 160;
  fb.capacitor = 200;
  fb.kicker_ready = true;
  fb.ball_in_barrier = true;
  base.reply(fb);
  std::vector<sslkit::Envelope> envs;
  for (int i = 0; i < 200 && envs.empty(); ++i) {
    ::usleep(5'000);
    envs = radio.feedback();
  }
  ASSERT_EQ(envs.size(), 1u);
  ASSERT_TRUE(envs[0].has_feedback());
  ASSERT_EQ(envs[0].feedback().feedback_size(), 1);
  const auto& rf = envs[0].feedback().feedback(0);
  EXPECT_EQ(rf.id(), 5u);
  EXPECT_NEAR(rf.battery(), 16.0f, 1e-4);
  EXPECT_NEAR(rf.capacitor(), 200.0f, 1e-4);
  EXPECT_TRUE(rf.kicker_ready());
  EXPECT_TRUE(rf.ball_in_barrier());
  EXPECT_EQ(rf.last_seq(), f.seq);
  EXPECT_GT(rf.latency(), 0.0f);
  EXPECT_LT(rf.latency(), 1.0f);

  // No new command: repeats, then zero velocity with the timeout flag after 100 ms.
  frames = base.read_until([](const CommandFrame& g) { return has_flag(g, kFlagTimeout); });
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.back().robots[0].vx, 0);
  EXPECT_EQ(frames.back().robots[0].trigger, Trigger::Off);
  // Repeats of the live command came at 100 Hz in between.
  int repeats = 0;
  for (const auto& g : frames) repeats += g.robots[0].vx == 1250;
  EXPECT_GE(repeats, 3);

  // End of input: stop frames, then a clean exit.
  radio.close_stdin();
  frames = base.read_until([](const CommandFrame& g) { return has_flag(g, kFlagStop); });
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.back().robots[0].vx, 0);
  EXPECT_FALSE(frames.back().robots[0].charge);
  EXPECT_EQ(radio.wait(), 0) << radio.err();
  // --stats: the final table has robot 5 with one feedback and a measured latency.
  const std::string& err = radio.err();
  const std::size_t table = err.rfind("robot  sent");
  ASSERT_NE(table, std::string::npos) << err;
  const std::size_t row = err.find("\n    5 ", table);
  ASSERT_NE(row, std::string::npos) << err;
  const std::string line = err.substr(row + 1, err.find('\n', row + 1) - row - 1);
  unsigned id = 0, sent = 0, nfb = 0, stale = 0;
  double txs = 0, fbs = 0, drop = 0, p50 = 0;
  ASSERT_EQ(std::sscanf(line.c_str(), "%u %u %lf %u %lf %lf %u %lf", &id, &sent, &txs, &nfb, &fbs, &drop, &stale, &p50), 8)
      << line;
  EXPECT_GE(sent, 5u);  // live repeats + timeout cycles + stop cycles; exact count depends on timing
  EXPECT_EQ(nfb, 1u);
  EXPECT_GE(drop, 50.0);  // one answer for several cycles
  EXPECT_GT(stale, 0u);
  EXPECT_GT(p50, 0.0);
}

TEST(RadioE2E, SigtermSendsStopFramesBeforeExiting) {
  BaseStation base;
  Radio radio({"--out", "serial:" + base.device(), "--stop-cycles", "3"});
  radio.send_line(command_json(2, 0.5f));
  base.read_until([](const CommandFrame& f) { return f.count == 1 && f.robots[0].vx == 500; });
  radio.signal(SIGTERM);
  int stops = 0;
  base.read_until([&](const CommandFrame& f) {
    stops += has_flag(f, kFlagStop);
    return stops == 3;
  });
  EXPECT_EQ(stops, 3);
  EXPECT_EQ(radio.wait(), 0) << radio.err();  // a clean stop, not death by the signal
}

// UDP socket on loopback with an ephemeral port, for the simulator stand-ins.
struct Udp {
  int fd = -1;
  std::uint16_t port = 0;
  Udp() {
    fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
  }
  ~Udp() { ::close(fd); }
  bool receive(std::string& data, sockaddr_in* from, int timeout_ms = 3000) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return false;
    data.resize(65536);
    socklen_t len = sizeof(sockaddr_in);
    const ssize_t n = ::recvfrom(fd, data.data(), data.size(), 0, reinterpret_cast<sockaddr*>(from), &len);
    if (n < 0) return false;
    data.resize(static_cast<std::size_t>(n));
    return true;
  }
  void send_to(const std::string& data, std::uint16_t to_port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(to_port);
    ::sendto(fd, data.data(), data.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
  }
  void send_to(const std::string& data, const sockaddr_in& to) {
    ::sendto(fd, data.data(), data.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  }
};

std::uint16_t free_udp_port() {
  Udp u;
  return u.port;  // closed again when u goes; a tiny race, fine on a test host
}

TEST(RadioE2E, GrsimPacketsAndRobotStatusFeedback) {
  Udp grsim;
  const std::uint16_t status_port = free_udp_port();
  Radio radio({"--out", "grsim://127.0.0.1:" + std::to_string(grsim.port), "--team", "yellow",
               "--status-port", std::to_string(status_port), "--chip-angle", "30"});
  radio.send_line(command_json(7, -0.75f, "YELLOW"));
  std::string dgram;
  sockaddr_in from{};
  ::grSim_Packet p;
  bool got = false;
  for (int i = 0; i < 20 && !got; ++i) {
    ASSERT_TRUE(grsim.receive(dgram, &from));
    ASSERT_TRUE(p.ParseFromString(dgram));
    got = p.commands().robot_commands_size() == 1 && p.commands().robot_commands(0).veltangent() < 0;
  }
  ASSERT_TRUE(got);
  EXPECT_TRUE(p.commands().isteamyellow());
  const auto& r = p.commands().robot_commands(0);
  EXPECT_EQ(r.id(), 7u);
  EXPECT_FLOAT_EQ(r.veltangent(), -0.75f);
  EXPECT_FLOAT_EQ(r.velnormal(), 0.25f);
  EXPECT_FLOAT_EQ(r.velangular(), -1.5f);
  EXPECT_FLOAT_EQ(r.kickspeedx(), 4.0f);  // flat kick: no vertical part
  EXPECT_FLOAT_EQ(r.kickspeedz(), 0.0f);
  EXPECT_TRUE(r.spinner());

  ::Robots_Status st;
  auto* s = st.add_robots_status();
  s->set_robot_id(7);
  s->set_infrared(true);
  s->set_flat_kick(false);
  s->set_chip_kick(false);
  Udp sender;
  sender.send_to(st.SerializeAsString(), status_port);
  std::vector<sslkit::Envelope> envs;
  for (int i = 0; i < 200 && envs.empty(); ++i) {
    ::usleep(5'000);
    envs = radio.feedback();
  }
  ASSERT_EQ(envs.size(), 1u);
  const auto& fb = envs[0].feedback().feedback(0);
  EXPECT_EQ(fb.id(), 7u);
  EXPECT_EQ(fb.team(), ::YELLOW);
  EXPECT_TRUE(fb.ball_in_barrier());
  radio.close_stdin();
  // The stop cycle reaches grSim too.
  bool stopped = false;
  for (int i = 0; i < 30 && !stopped; ++i) {
    if (!grsim.receive(dgram, &from, 2000)) break;
    ASSERT_TRUE(p.ParseFromString(dgram));
    stopped = p.commands().robot_commands(0).veltangent() == 0.0f &&
              p.commands().robot_commands(0).kickspeedx() == 0.0f;
  }
  EXPECT_TRUE(stopped);
  EXPECT_EQ(radio.wait(), 0) << radio.err();
}

TEST(RadioE2E, SimulationProtocolControlAndResponse) {
  Udp sim;
  Radio radio({"--out", "simctl://127.0.0.1:" + std::to_string(sim.port), "--team", "blue",
               "--chip-angle", "40", "--dribbler-rpm", "3000"});
  std::string chip = command_json(1, 2.0f);
  chip.replace(chip.find("KICK_FLAT"), 9, "KICK_CHIP");
  radio.send_line(chip);
  std::string dgram;
  sockaddr_in from{};
  ::RobotControl rc;
  bool got = false;
  for (int i = 0; i < 20 && !got; ++i) {
    ASSERT_TRUE(sim.receive(dgram, &from));
    ASSERT_TRUE(rc.ParseFromString(dgram));
    got = rc.robot_commands_size() == 1 && rc.robot_commands(0).move_command().local_velocity().forward() > 1.0f;
  }
  ASSERT_TRUE(got);
  const auto& r = rc.robot_commands(0);
  EXPECT_EQ(r.id(), 1u);
  EXPECT_FLOAT_EQ(r.move_command().local_velocity().forward(), 2.0f);
  EXPECT_FLOAT_EQ(r.move_command().local_velocity().left(), 0.25f);
  EXPECT_FLOAT_EQ(r.move_command().local_velocity().angular(), -1.5f);
  EXPECT_FLOAT_EQ(r.kick_speed(), 4.0f);
  EXPECT_FLOAT_EQ(r.kick_angle(), 40.0f);
  EXPECT_FLOAT_EQ(r.dribbler_speed(), 3000.0f);

  ::RobotControlResponse resp;
  auto* f = resp.add_feedback();
  f->set_id(1);
  f->set_dribbler_ball_contact(true);
  sim.send_to(resp.SerializeAsString(), from);  // answer to the sender's socket
  std::vector<sslkit::Envelope> envs;
  for (int i = 0; i < 200 && envs.empty(); ++i) {
    ::usleep(5'000);
    envs = radio.feedback();
  }
  ASSERT_GE(envs.size(), 1u);
  const auto& fb = envs[0].feedback().feedback(0);
  EXPECT_EQ(fb.id(), 1u);
  EXPECT_EQ(fb.team(), ::BLUE);
  EXPECT_TRUE(fb.dribbler_ball_contact());
  EXPECT_GE(fb.latency(), 0.0f);
  radio.close_stdin();
  EXPECT_EQ(radio.wait(), 0) << radio.err();
}

TEST(RadioE2E, DryRunTextRecordsFromAFile) {
  char path[] = "/tmp/sslkit-radio-XXXXXX";
  const int fd = ::mkstemp(path);
  ASSERT_GE(fd, 0);
  const std::string in = command_json(3, 1.0f) + "\n";
  ASSERT_EQ(::write(fd, in.data(), in.size()), static_cast<ssize_t>(in.size()));
  ::close(fd);
  const std::string out = std::string(path) + ".txt";
  Radio radio({"--in", path, "--out", out, "--stop-cycles", "2"});
  EXPECT_EQ(radio.wait(), 0) << radio.err();
  std::FILE* f = std::fopen(out.c_str(), "r");
  ASSERT_NE(f, nullptr);
  std::vector<std::string> lines;
  char buf[512];
  while (std::fgets(buf, sizeof buf, f)) lines.emplace_back(buf);
  std::fclose(f);
  ::unlink(path);
  ::unlink(out.c_str());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0],
            "cycle=0 t=0.000000 team=blue id=3 vf=1.000 vl=0.250 va=-1.500 kick=flat:4.00@barrier "
            "dribbler=1.00 charge=1 flags=feedback\n");
  for (int i = 1; i < 3; ++i) {
    EXPECT_NE(lines[i].find("id=3 vf=0.000 vl=0.000 va=0.000 kick=none dribbler=0.00 charge=0 flags=feedback,stop"),
              std::string::npos)
        << lines[i];
  }
}

TEST(RadioE2E, UsageErrors) {
  Radio bad_rate({"--out", "-", "--rate", "500"});
  EXPECT_EQ(bad_rate.wait(), 2);
  Radio bad_out({"--out", "udp://127.0.0.1:5"});
  EXPECT_EQ(bad_out.wait(), 2);
  EXPECT_NE(bad_out.err().find("ssl-radio: error:"), std::string::npos) << bad_out.err();
  Radio no_dev({"--out", "serial:/nonexistent/tty"});
  EXPECT_EQ(no_dev.wait(), 1);
}

// The run loop in-process, with a fake transport: last command, then stop cycles.
class FakeTransport : public Transport {
 public:
  void send(const Cycle& c) override { cycles.push_back(c); }
  std::string describe() const override { return "fake"; }
  std::vector<Cycle> cycles;
};

TEST(RadioRunner, FakeTransportGetsCommandThenStopCycles) {
  struct OneCommand : CommandInput {
    int left = 1;
    int next(sslkit::Envelope& env, int) override {
      if (left == 0) return -1;
      --left;
      env.Clear();
      auto* c = env.mutable_commands()->add_commands();
      c->set_id(9);
      c->set_vel_forward(0.5f);
      return 1;
    }
    int poll_fd() const override { return -1; }
    bool ready() const override { return true; }
  } src;
  FakeTransport t;
  RunOptions ro;
  ro.stop_cycles = 4;
  ro.team_given = true;
  const RunResult r = run_radio(src, t, [](const sslkit::Envelope&) {}, ro, stderr);
  EXPECT_EQ(r.messages_in, 1u);
  ASSERT_EQ(t.cycles.size(), 5u);
  EXPECT_FLOAT_EQ(t.cycles[0].robots[0].sp.vel_forward, 0.5f);
  for (std::size_t i = 1; i < 5; ++i) {
    EXPECT_TRUE(t.cycles[i].stop);
    EXPECT_TRUE(t.cycles[i].robots[0].flags & kFlagStop);
    EXPECT_GE(t.cycles[i].t_ns - t.cycles[i - 1].t_ns, 5 * kMs - kMs / 10);  // min gap apart
  }
}

// Input for the runner tests: a list of messages, then end of input or an exception.
struct ListInput : CommandInput {
  std::vector<sslkit::Envelope> msgs;
  std::size_t next_i = 0;
  bool throw_at_end = false;
  int next(sslkit::Envelope& env, int) override {
    if (next_i == msgs.size()) {
      if (throw_at_end) throw sslkit::DataError("broken input", "test:42");
      return -1;
    }
    env = msgs[next_i++];
    return 1;
  }
  int poll_fd() const override { return -1; }
  bool ready() const override { return true; }
};

sslkit::Envelope command_env(unsigned id, float vx, ::Team team) {
  sslkit::Envelope env;
  env.mutable_commands()->set_team(team);
  auto* c = env.mutable_commands()->add_commands();
  c->set_id(id);
  c->set_vel_forward(vx);
  return env;
}

TEST(RadioRunner, TeamComesFromTheStreamWhenNotGiven) {
  ListInput in;
  in.msgs.push_back(command_env(2, 1.0f, ::YELLOW));
  FakeTransport t;
  RunOptions ro;
  ro.team_given = false;
  ro.stop_cycles = 1;
  run_radio(in, t, [](const sslkit::Envelope&) {}, ro, stderr);
  ASSERT_EQ(t.cycles.size(), 2u);
  EXPECT_TRUE(t.cycles[0].yellow);
  EXPECT_TRUE(t.cycles[1].yellow);
  EXPECT_FLOAT_EQ(t.cycles[0].robots[0].sp.vel_forward, 1.0f);
}

TEST(RadioRunner, InputErrorStillSendsStopCyclesThenThrows) {
  ListInput in;
  in.msgs.push_back(command_env(4, 2.0f, ::BLUE));
  in.throw_at_end = true;
  FakeTransport t;
  RunOptions ro;
  ro.stop_cycles = 2;
  EXPECT_THROW(run_radio(in, t, [](const sslkit::Envelope&) {}, ro, stderr), sslkit::DataError);
  ASSERT_GE(t.cycles.size(), 2u);
  EXPECT_TRUE(t.cycles.back().stop);
  EXPECT_TRUE(t.cycles[t.cycles.size() - 2].stop);
}

}  // namespace
}  // namespace sslkit::radio
