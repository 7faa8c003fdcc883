// Emulation test: runs the firmware's emulation image on QEMU netduinoplus2 and
// talks to it like a base station. USART1 (console) and USART2 (radio, COBS
// frames as ssl-radio's serial transport writes them) are unix sockets; the
// console bytes are also written to WORKDIR/uart1.log. Time is emulated with
// -icount shift=0,sleep=off, so every timing check is in emulated time.
//
// Checks: ready line; one feedback frame per command (id, last seq, rx count,
// wheel speeds near the kinematic set-points); corrupt frames, garbage and
// other robots' frames get no reply; decoded commands on the console; the
// timing bench of one 1 kHz control step; the 100 ms watchdog stop; exit code.
//
// With --ssl-radio BIN the radio side is the real ssl-radio instead: USART2 is
// a pty, `ssl-radio --out serial:PTY` is fed command lines on stdin, and its
// feedback stream (stdout) is checked; then it is killed to prove the watchdog.
//
// Exit 0 = pass, 1 = fail, 77 = skipped (reason printed).
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/kinematics.hpp"
#include "radio/codec.hpp"

namespace {

namespace radio = sslkit::radio;
using Clock = std::chrono::steady_clock;
int g_pass = 0, g_fail = 0;
const Clock::time_point g_start = Clock::now();
void check(bool ok, const std::string& what) {
  const double t = std::chrono::duration<double>(Clock::now() - g_start).count();
  std::printf("%s: [%5.2f s] %s\n", ok ? "ok  " : "FAIL", t, what.c_str());
  (ok ? g_pass : g_fail)++;
}

struct Qemu {
  pid_t pid = -1;
  ~Qemu() { kill_now(); }
  void kill_now() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      pid = -1;
    }
  }
  // Waits up to ms for the exit; returns the exit code or -1.
  int wait_exit(int ms) {
    for (auto end = Clock::now() + std::chrono::milliseconds(ms); Clock::now() < end;) {
      int st = 0;
      if (::waitpid(pid, &st, WNOHANG) == pid) {
        pid = -1;
        return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return -1;
  }
};

int connect_unix(const std::string& path, int timeout_ms) {
  for (auto end = Clock::now() + std::chrono::milliseconds(timeout_ms); Clock::now() < end;) {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
      ::fcntl(fd, F_SETFL, O_NONBLOCK);
      return fd;
    }
    ::close(fd);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return -1;
}

struct Link {
  int con = -1, radio_fd = -1;
  std::string console;  // everything USART1 sent
  std::ofstream log;
  radio::CobsReceiver rx;
  std::vector<std::vector<std::uint8_t>> frames;  // decoded USART2 frames

  void pump(int ms) {
    pollfd p[2] = {{con, POLLIN, 0}, {radio_fd, POLLIN, 0}};
    if (::poll(p, radio_fd >= 0 ? 2 : 1, ms) <= 0) return;
    char buf[4096];
    ssize_t n;
    while ((n = ::read(con, buf, sizeof buf)) > 0) {
      console.append(buf, static_cast<std::size_t>(n));
      log.write(buf, n);
      log.flush();
    }
    while (radio_fd >= 0 && (n = ::read(radio_fd, buf, sizeof buf)) > 0)
      for (ssize_t i = 0; i < n; ++i)
        if (rx.push(static_cast<std::uint8_t>(buf[i])) == radio::CobsReceiver::Event::Frame)
          frames.emplace_back(rx.data(), rx.data() + rx.size());
  }
  bool wait_console(const std::string& needle, std::size_t from, int ms) {
    for (auto end = Clock::now() + std::chrono::milliseconds(ms); Clock::now() < end;) {
      if (console.find(needle, from) != std::string::npos) return true;
      pump(10);
    }
    return console.find(needle, from) != std::string::npos;
  }
  // Waits for a whole console line starting with `needle`; returns it ("" on timeout).
  std::string wait_line(const std::string& needle, std::size_t from, int ms) {
    for (auto end = Clock::now() + std::chrono::milliseconds(ms);; pump(10)) {
      const std::size_t p = console.find(needle, from);
      const std::size_t e = p == std::string::npos ? p : console.find('\n', p);
      if (e != std::string::npos) return console.substr(p, e - p);
      if (Clock::now() >= end) return "";
    }
  }
  bool wait_frames(std::size_t count, int ms) {
    for (auto end = Clock::now() + std::chrono::milliseconds(ms); Clock::now() < end && frames.size() < count;)
      pump(5);
    return frames.size() >= count;
  }
  void send_radio(const std::vector<std::uint8_t>& bytes) {
    std::size_t off = 0;
    while (off < bytes.size()) {
      const ssize_t n = ::write(radio_fd, bytes.data() + off, bytes.size() - off);
      if (n > 0) off += static_cast<std::size_t>(n);
      else pump(1);
    }
  }
  void send_console(const std::string& s) {
    const std::string line = s + "\n";
    std::size_t off = 0;
    while (off < line.size()) {
      const ssize_t n = ::write(con, line.data() + off, line.size() - off);
      if (n > 0) off += static_cast<std::size_t>(n);
      else pump(1);
    }
  }
};

std::vector<std::uint8_t> framed_command(std::uint8_t id, std::uint8_t seq, float vx, float vy, float w,
                                         std::uint8_t flags = radio::kFlagFeedback) {
  radio::CommandFrame f;
  f.seq = seq;
  f.count = 1;
  f.robots[0].id = id;
  f.robots[0].vx = radio::velocity_to_air(vx);
  f.robots[0].vy = radio::velocity_to_air(vy);
  f.robots[0].omega = radio::angular_to_air(w);
  f.robots[0].flags = flags;
  std::uint8_t raw[radio::kCommandFrameSize];
  radio::encode_command(f, raw);
  std::uint8_t out[radio::kSerialFrameMax];
  const std::size_t n = radio::serial_frame(raw, sizeof raw, out, sizeof out);
  return {out, out + n};
}

long last_number_after(const std::string& text, const std::string& key) {
  const std::size_t p = text.rfind(key);
  return p == std::string::npos ? -1 : std::strtol(text.c_str() + p + key.size(), nullptr, 10);
}

// Emulated ms the robot has been commanded without a break: from the first
// "cmd" line after the last watchdog stop (at or after `from`) to the last one.
// A host stalled by machine load lets QEMU run on; the watchdog then stops the
// robot (correctly), and the continuous stretch starts again.
long continuous_ms(const std::string& console, std::size_t from) {
  std::size_t start = from;
  const std::size_t wd = console.rfind("watchdog: stop");
  if (wd != std::string::npos && wd >= from) start = wd;
  const std::size_t first = console.find("cmd t=", start);
  if (first == std::string::npos) return -1;
  const long t0 = std::strtol(console.c_str() + first + 6, nullptr, 10);
  return last_number_after(console, "cmd t=") - t0;
}


// Starts QEMU (under `timeout -s KILL`) with USART1 on a unix socket, and USART2
// on a unix socket or, with radio_pty set, on a pty whose path is returned.
bool start(Qemu& q, Link& L, const std::string& qemu, const std::string& elf, const std::string& workdir,
           std::string* radio_pty) {
  ::mkdir(workdir.c_str(), 0755);
  const std::string con_sock = workdir + "/con.sock", radio_sock = workdir + "/radio.sock";
  ::unlink(con_sock.c_str());
  ::unlink(radio_sock.c_str());
  int out[2];
  if (::pipe(out) != 0) return false;
  q.pid = ::fork();
  if (q.pid == 0) {
    ::dup2(out[1], 1);
    ::close(out[0]);
    const std::string c1 = "socket,id=con,path=" + con_sock + ",server=on,wait=on";
    const std::string c2 = radio_pty ? std::string("pty,id=radio")
                                     : "socket,id=radio,path=" + radio_sock + ",server=on,wait=on";
    // QEMU creates the chardevs in order and blocks on each wait=on socket until
    // we connect: console first (we connect in that order); a pty goes before
    // it so its name is printed before QEMU blocks.
    std::vector<std::string> args = {"timeout", "-s", "KILL", "50", qemu, "-M", "netduinoplus2",
        "-display", "none", "-monitor", "none", "-chardev", radio_pty ? c2 : c1,
        "-chardev", radio_pty ? c1 : c2, "-serial", "chardev:con", "-serial", "chardev:radio",
        "-semihosting-config", "enable=on,target=native", "-icount", "shift=0,sleep=off", "-kernel", elf};
    std::vector<char*> av;
    for (auto& a : args) av.push_back(a.data());
    av.push_back(nullptr);
    ::execvp("timeout", av.data());
    std::perror("exec timeout");
    ::_exit(127);
  }
  ::close(out[1]);
  if (radio_pty) {
    // QEMU prints "char device redirected to /dev/pts/N (label radio)" on stdout.
    std::string text;
    for (auto end = Clock::now() + std::chrono::seconds(10); Clock::now() < end;) {
      pollfd p{out[0], POLLIN, 0};
      if (::poll(&p, 1, 50) > 0) {
        char buf[256];
        const ssize_t n = ::read(out[0], buf, sizeof buf);
        if (n <= 0) break;
        text.append(buf, static_cast<std::size_t>(n));
      }
      std::smatch m;
      if (std::regex_search(text, m, std::regex("redirected to (/dev/pts/[0-9]+)"))) {
        *radio_pty = m[1];
        break;
      }
    }
    if (radio_pty->empty()) {
      std::printf("FAIL: QEMU did not report its pty (stdout: %s)\n", text.c_str());
      return false;
    }
  }
  L.log.open(workdir + "/uart1.log", std::ios::binary | std::ios::trunc);
  L.con = connect_unix(con_sock, 10000);
  if (!radio_pty) L.radio_fd = L.con >= 0 ? connect_unix(radio_sock, 10000) : -1;
  if (L.con < 0 || (!radio_pty && L.radio_fd < 0)) {
    std::printf("FAIL: could not connect to QEMU's sockets in %s\n", workdir.c_str());
    return false;
  }
  return true;
}

// A running ssl-radio with stdin/stdout/stderr pipes.
struct SslRadio {
  pid_t pid = -1;
  int in = -1, out = -1, err = -1;
  std::string out_text, err_text;
  bool start(const std::string& bin, const std::string& pty) {
    int i[2], o[2], e[2];
    if (::pipe(i) || ::pipe(o) || ::pipe(e)) return false;
    pid = ::fork();
    if (pid == 0) {
      ::dup2(i[0], 0);
      ::dup2(o[1], 1);
      ::dup2(e[1], 2);
      for (int fd : {i[0], i[1], o[0], o[1], e[0], e[1]}) ::close(fd);
      const std::string outarg = "serial:" + pty;
      // --timeout 2000: the host-side staleness limit is not under test here, and a
      // loaded CI machine must not turn our paced commands into timeout frames.
      ::execl(bin.c_str(), bin.c_str(), "--out", outarg.c_str(), "--rate", "60", "--timeout", "2000",
              "--team", "blue", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(i[0]);
    ::close(o[1]);
    ::close(e[1]);
    in = i[1];
    out = o[0];
    err = e[0];
    ::fcntl(out, F_SETFL, O_NONBLOCK);
    ::fcntl(err, F_SETFL, O_NONBLOCK);
    return pid > 0;
  }
  void drain() {
    char buf[4096];
    ssize_t n;
    while (out >= 0 && (n = ::read(out, buf, sizeof buf)) > 0) out_text.append(buf, static_cast<std::size_t>(n));
    while (err >= 0 && (n = ::read(err, buf, sizeof buf)) > 0) err_text.append(buf, static_cast<std::size_t>(n));
  }
  void send(const std::string& line) {
    const std::string l = line + "\n";
    if (::write(in, l.data(), l.size()) != static_cast<ssize_t>(l.size())) std::printf("short write to ssl-radio\n");
  }
  void close_stdin() {
    ::close(in);
    in = -1;
  }
  int wait_exit(int ms) {
    for (auto end = Clock::now() + std::chrono::milliseconds(ms); Clock::now() < end;) {
      int st = 0;
      drain();
      if (::waitpid(pid, &st, WNOHANG) == pid) {
        pid = -1;
        drain();
        return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return -1;
  }
  void kill9() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      pid = -1;
    }
  }
  ~SslRadio() {
    kill9();
    for (int fd : {in, out, err})
      if (fd >= 0) ::close(fd);
  }
};

std::size_t count_of(const std::string& text, const std::regex& re, std::size_t from = 0) {
  const std::string sub = text.substr(std::min(from, text.size()));
  return static_cast<std::size_t>(std::distance(std::sregex_iterator(sub.begin(), sub.end(), re),
                                                std::sregex_iterator()));
}

// Paces command lines into ssl-radio until the firmware has applied `cmds`
// commands since `from` and `emu_ms` of emulated time have passed.
void drive(SslRadio& r, Link& L, std::size_t from, std::size_t cmds, long emu_ms, const std::string& json) {
  const std::regex cmd_re("cmd t=");
  for (auto end = Clock::now() + std::chrono::seconds(30); Clock::now() < end;) {
    r.send(json);
    r.drain();
    // ~25 lines/s on top of ssl-radio's own 60 Hz repeats: enough traffic, and
    // QEMU (slow on a loaded machine) does not fall behind the pty.
    for (int k = 0; k < 4; ++k) L.pump(10);
    if (count_of(L.console, cmd_re, from) >= cmds && continuous_ms(L.console, from) >= emu_ms) return;
  }
}

int run_ssl_radio(const std::string& qemu, const std::string& elf, const std::string& workdir,
                  const std::string& bin) {
  if (::access(bin.c_str(), X_OK) != 0) {
    std::printf("SKIP: %s not built\n", bin.c_str());
    return 77;
  }
  Qemu q;
  Link L;
  std::string pty;
  if (!start(q, L, qemu, elf, workdir, &pty)) return 1;
  check(L.wait_console("fw ready id=3", 0, 15000), "firmware printed its ready line (radio on " + pty + ")");
  const float vx = 0.5f, vy = 0.2f, w = 1.0f;
  const std::string json =
      "{\"commands\":{\"team\":\"BLUE\",\"commands\":[{\"id\":3,\"vel_forward\":0.5,\"vel_left\":0.2,"
      "\"vel_angular\":1.0,\"kick\":\"KICK_NONE\",\"charge\":true}]}}";

  // Run 1: ssl-radio drives the robot, then stdin closes: stop frames, exit 0.
  {
    SslRadio r;
    check(r.start(bin, pty), "ssl-radio started: --out serial:" + pty);
    drive(r, L, 0, 30, 300, json);
    r.close_stdin();
    const int code = r.wait_exit(10000);
    check(code == 0, "ssl-radio exited 0 after EOF (got " + std::to_string(code) + "; stderr: " + r.err_text + ")");
    L.pump(200);
    const std::size_t cmds = count_of(L.console, std::regex(
        "cmd t=[0-9]+ seq=[0-9]+ vx=0\\.500 vy=0\\.200 w=1\\.000 kick=0\\.00/flat trig=off charge=1 drib=0\\.00 flags=1"));
    check(cmds >= 30, "firmware decoded " + std::to_string(cmds) + " ssl-radio commands (vx 0.5, vy 0.2, w 1.0)");
    // Generous: on a loaded machine QEMU may still be working through the pty backlog.
    check(L.wait_console("stop flag t=", 0, 30000), "ssl-radio's stop frames stopped the motors at once");
    // Feedback envelopes from ssl-radio's stdout. The wheel check uses the last
    // one from before the stop frames (their seqs are read off the console).
    std::vector<int> stop_seqs;
    const std::regex stop_re("cmd t=[0-9]+ seq=([0-9]+) [^\n]* flags=3");
    for (std::sregex_iterator it(L.console.begin(), L.console.end(), stop_re), e; it != e; ++it)
      stop_seqs.push_back(std::stoi((*it)[1]));
    std::size_t fbs = 0;
    std::vector<std::vector<float>> all_wheels;
    std::vector<int> all_seqs;
    float max_cap = 0.0f;
    std::istringstream lines(r.out_text);
    std::string line;
    while (std::getline(lines, line)) {
      const auto j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_discarded() || !j.contains("feedback")) continue;
      for (const auto& f : j["feedback"].value("feedback", nlohmann::json::array())) {
        if (f.value("id", 0) != 3) continue;
        ++fbs;
        max_cap = std::max(max_cap, f.value("capacitor", 0.0f));
        const char* key = f.contains("wheel_speeds") ? "wheel_speeds" : "wheelSpeeds";
        if (f.contains(key) && f[key].size() == 4) {
          std::vector<float> ws;
          for (const auto& x : f[key]) ws.push_back(x.get<float>());
          all_wheels.push_back(ws);
          all_seqs.push_back(f.value(f.contains("last_seq") ? "last_seq" : "lastSeq", -1));
        }
      }
    }
    std::vector<float> wheels;
    for (std::size_t k = all_wheels.size(); !stop_seqs.empty() && k-- > 0;) {
      // Skip replies to the stop cycles: seqs from the first stop seq on (mod 256).
      const int ahead = (all_seqs[k] - stop_seqs.front() + 256) % 256;
      if (ahead >= 16) {
        wheels = all_wheels[k];
        break;
      }
    }
    check(!stop_seqs.empty(), "stop frames seen on the console (" + std::to_string(stop_seqs.size()) + ")");
    check(L.console.find("off -> charging") != std::string::npos && max_cap >= 10.0f,
          "charge=true started the kicker charging (capacitor up to " + std::to_string(max_cap) +
              " V in ssl-radio's feedback)");
    check(fbs >= 20, "ssl-radio printed " + std::to_string(fbs) + " feedback messages from robot 3");
    const fw::WheelArray sp = fw::Kinematics().to_wheels({vx, vy, w});
    bool ok = wheels.size() == 4;
    std::string got;
    for (std::size_t i = 0; i < wheels.size(); ++i) {
      got += std::to_string(wheels[i]) + "/" + std::to_string(sp[i]) + " ";
      ok = ok && std::fabs(wheels[i] - sp[i]) <= 0.1f * std::fabs(sp[i]) + 0.3f;
    }
    check(ok, "feedback wheel speeds through ssl-radio reach the set-points (got/want: " + got + ")");
  }

  // Run 2: the host dies (SIGKILL, no stop frames): the watchdog stops the robot.
  {
    SslRadio r;
    const std::size_t from = L.console.size();
    check(r.start(bin, pty), "ssl-radio restarted");
    drive(r, L, from, 10, 50, json);
    r.kill9();
    // The stop that follows the last frame (frames still in the pty arrive first).
    std::string wd;
    std::size_t wp = std::string::npos;
    for (auto end = Clock::now() + std::chrono::seconds(20); wd.empty() && Clock::now() < end; L.pump(10)) {
      const std::size_t last_cmd = L.console.rfind("cmd t=");
      wp = last_cmd == std::string::npos ? last_cmd : L.console.find("watchdog: stop", last_cmd);
      const std::size_t nl = wp == std::string::npos ? wp : L.console.find('\n', wp);
      if (nl != std::string::npos) wd = L.console.substr(wp, nl - wp);
    }
    check(!wd.empty(), "watchdog fired after the host died: " + wd);
    const long t_stop = last_number_after(wd, "stop t=");
    const long t_cmd = last_number_after(L.console.substr(0, wp), "cmd t=");
    check(last_number_after(wd, "last=") == t_cmd && t_stop - t_cmd <= 100 && t_stop - t_cmd >= 99,
          "motors stopped " + std::to_string(t_stop - t_cmd) + " ms (emulated) after ssl-radio's last frame (bar 100 ms)");
  }
  L.send_console("quit 0");
  const int code = q.wait_exit(10000);
  check(code == 0, "QEMU exited with the firmware's code 0 (got " + std::to_string(code) + ")");
  std::printf("%d passed, %d failed (console log: %s/uart1.log)\n", g_pass, g_fail, workdir.c_str());
  return g_fail == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string qemu, elf, workdir = "fw-emu", ssl_radio;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--qemu") qemu = argv[i + 1];
    else if (k == "--elf") elf = argv[i + 1];
    else if (k == "--workdir") workdir = argv[i + 1];
    else if (k == "--ssl-radio") ssl_radio = argv[i + 1];
  }
  if (qemu.empty() || ::access(qemu.c_str(), X_OK) != 0) {
    std::printf("SKIP: qemu-system-arm not found (scripts/setup.sh installs qemu-system-arm)\n");
    return 77;
  }
  if (::access(elf.c_str(), R_OK) != 0) {
    std::printf("SKIP: emulation image %s not built (arm-none-eabi toolchain missing or SSLKIT_FIRMWARE=OFF)\n",
                elf.c_str());
    return 77;
  }
  if (!ssl_radio.empty()) return run_ssl_radio(qemu, elf, workdir, ssl_radio);
  Qemu q;
  Link L;
  if (!start(q, L, qemu, elf, workdir, /*radio_pty=*/nullptr)) return 1;
  // QEMU drops bytes sent before the USARTs are enabled: wait for the banner.
  check(L.wait_console("fw ready id=3", 0, 15000), "firmware printed its ready line");

  // 1. Commands at a steady pace until 300 ms of emulated time have passed.
  const float vx = 0.5f, vy = 0.2f, w = 1.0f;
  int sent = 0, replies_ok = 0;
  radio::Feedback fb{};
  for (int k = 0; k < 400; ++k) {
    const auto seq = static_cast<std::uint8_t>(k);
    const std::size_t before = L.frames.size();
    L.send_radio(framed_command(3, seq, vx, vy, w));
    ++sent;
    if (!L.wait_frames(before + 1, 3000)) break;
    const auto& f = L.frames.back();
    if (radio::decode_feedback(f.data(), f.size(), fb) == radio::Status::Ok && fb.id == 3 &&
        fb.last_seq == seq && fb.rx_count == static_cast<std::uint8_t>(k + 1))
      ++replies_ok;
    L.pump(0);
    if (continuous_ms(L.console, 0) >= 300) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(8));
  }
  check(replies_ok == sent && sent > 5,
        "one valid feedback frame per command (" + std::to_string(replies_ok) + "/" + std::to_string(sent) +
            ", continuous for " + std::to_string(continuous_ms(L.console, 0)) + " ms emulated)");
  const fw::WheelArray sp = fw::Kinematics().to_wheels({vx, vy, w});
  bool wheels_ok = true;
  std::string wheels;
  for (int i = 0; i < 4; ++i) {
    const float got = radio::wheel_speed_from_air(fb.wheel[i]);
    wheels += std::to_string(got) + "/" + std::to_string(sp[i]) + " ";
    wheels_ok = wheels_ok && std::fabs(got - sp[i]) <= 0.1f * std::fabs(sp[i]) + 0.3f;
  }
  check(wheels_ok, "feedback wheel speeds reach the kinematic set-points (got/want rad/s: " + wheels + ")");
  check(std::regex_search(L.console, std::regex("cmd t=[0-9]+ seq=0 vx=0\\.500 vy=0\\.200 w=1\\.000")),
        "console reports the decoded command");

  // 2. Timing of one control step with the motors running (commands fresh).
  std::size_t mark = L.console.size();
  L.send_radio(framed_command(3, 200, vx, vy, w));
  L.send_console("bench 2000");
  const std::string bench_line = L.wait_line("bench n=2000", mark, 20000);
  check(!bench_line.empty(), "bench ran");
  std::printf("     %s\n", bench_line.c_str());
  check(bench_line.find("motors=on") != std::string::npos, "bench measured the motors-on path");
  const long mean_ns = last_number_after(bench_line, "mean=");
  const long worst_ns = last_number_after(bench_line, "worst=");
  // Emulated ns = executed instructions (icount shift=0). Budget: 10 % of
  // 168000 cycles. Bound per instruction: 8 cycles (2-cycle load/store plus 5
  // flash wait states on a fetch that misses the ART cache, plus pipeline
  // refill), and at most 9 VDIV/VSQRT at 14 cycles (counted in the image).
  check(worst_ns > 0 && worst_ns * 8 + 9 * 14 <= 16800,
        "one control step: mean " + std::to_string(mean_ns) + ", worst " + std::to_string(worst_ns) +
            " instructions; bound " + std::to_string(worst_ns * 8 + 9 * 14) +
            " cycles <= 16800 (10 % of 1 ms at 168 MHz)");

  // 3. Corrupt, garbage, other robot: no reply, counted, and the link resyncs.
  L.wait_frames(L.frames.size() + 1, 3000);  // the reply to seq 200
  L.pump(50);
  const std::size_t nf = L.frames.size();
  mark = L.console.size();
  auto bad = framed_command(3, 201, vx, vy, w);
  bad[10] ^= 0x04;
  L.send_radio(bad);
  L.send_radio({0x13, 0x37, 0xFF, 0x42});  // line noise without a delimiter
  L.send_radio(framed_command(4, 202, vx, vy, w));
  L.send_radio(framed_command(3, 203, vx, vy, w));
  L.wait_frames(nf + 1, 3000);
  L.pump(200);
  check(L.frames.size() == nf + 1, "exactly one reply (to the good frame after noise), got " +
                                       std::to_string(L.frames.size() - nf));
  if (L.frames.size() > nf)
    check(radio::decode_feedback(L.frames[nf].data(), L.frames[nf].size(), fb) == radio::Status::Ok &&
              fb.last_seq == 203, "that reply answers seq 203");
  check(L.wait_console("rx bad", mark, 3000), "corrupt frame reported on the console");

  // 4. Watchdog: stop sending; motors must stop <= 100 ms (emulated) after the last frame.
  mark = L.console.find("seq=203");  // search from the last valid frame on
  if (mark == std::string::npos) mark = L.console.size();
  const std::string wd_line = L.wait_line("watchdog: stop", mark, 20000);
  check(!wd_line.empty(), "watchdog fired: " + wd_line);
  const std::size_t wp = L.console.find("watchdog: stop", mark);
  const long t_stop = last_number_after(wd_line, "stop t=");
  const long last_ms = last_number_after(wd_line, "last=");
  const long t_cmd = last_number_after(L.console.substr(0, wp), "cmd t=");
  check(last_ms == t_cmd, "watchdog counts from the last valid frame (t=" + std::to_string(t_cmd) + ")");
  check(t_stop - t_cmd <= 100 && t_stop - t_cmd >= 99,
        "motors stopped " + std::to_string(t_stop - t_cmd) + " ms after the last frame (bar 100 ms)");
  mark = L.console.size();
  L.send_console("status");
  check(L.wait_console("motors=off", mark, 5000), "status reports motors off");

  // 5. Clean end through semihosting.
  L.send_console("quit 0");
  const int code = q.wait_exit(10000);
  check(code == 0, "QEMU exited with the firmware's code 0 (got " + std::to_string(code) + ")");
  std::printf("%d passed, %d failed (console log: %s/uart1.log)\n", g_pass, g_fail, workdir.c_str());
  return g_fail == 0 ? 0 : 1;
}
