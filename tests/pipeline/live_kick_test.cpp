// One live free kick through the real pipeline on loopback (scripts/live-kick.sh):
// ssl-evaluate serve --free-kick blue + ssl-vision-fuse | ssl-plan-freekick | ssl-radio
// --out simctl://. Real time (about 8-13 s). Skipped only when loopback multicast is unavailable.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

// Joins a group on 127.0.0.1, sends one datagram to it on 127.0.0.1, and waits for it.
bool loopback_multicast_works() {
  int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(40977);
  a.sin_addr.s_addr = inet_addr("224.5.23.9");
  int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  ip_mreq m{};
  m.imr_multiaddr.s_addr = inet_addr("224.5.23.9");
  m.imr_interface.s_addr = inet_addr("127.0.0.1");
  in_addr lo{};
  lo.s_addr = inet_addr("127.0.0.1");
  unsigned char ttl = 0, loop = 1;
  bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
            ::setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) == 0 &&
            ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_IF, &lo, sizeof lo) == 0 &&
            ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl) == 0 &&
            ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) == 0 &&
            ::sendto(fd, "x", 1, 0, reinterpret_cast<sockaddr*>(&a), sizeof a) == 1;
  if (ok) {
    pollfd p{fd, POLLIN, 0};
    char c;
    ok = ::poll(&p, 1, 1000) == 1 && ::recv(fd, &c, 1, 0) == 1;
  }
  ::close(fd);
  return ok;
}

// key=value fields of the outcome line.
std::map<std::string, std::string> fields(const std::string& line) {
  std::map<std::string, std::string> f;
  std::istringstream in(line);
  std::string kv;
  while (in >> kv) {
    auto eq = kv.find('=');
    if (eq != std::string::npos) f[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  return f;
}

// Runs a shell command, returns its stdout (and stderr) and exit status.
std::string run(const std::string& cmd, int* status) {
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  if (!p) return out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  int st = ::pclose(p);
  *status = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
  return out;
}

const std::set<std::string> kOutcomes = {"goal", "own_goal", "invalid_goal", "out", "possession_lost",
                                         "double_touch", "timeout", "placement_failed"};

// The baseline for "our robots moved": with nobody sending commands, the kickers stay put
// (only the defence moves), and the referee model still ends the episode with an outcome.
TEST(PipelineLiveKick, ServeAloneEndsAndOurRobotsStayPut) {
  if (!loopback_multicast_works()) GTEST_SKIP() << "multicast on 127.0.0.1 is unavailable here";
  const int base = 47000 + (::getpid() % 300) * 10;
  auto port = [&](int k) { return std::to_string(base + k); };
  int status = -1;
  std::string out = run(std::string(SSLKIT_TOOLS_DIR) + "/ssl-evaluate serve --free-kick blue --speed 0 --duration 30" +
                            " --vision udp://224.5.23.2:" + port(0) + " --referee udp://224.5.23.1:" + port(1) +
                            " --grsim-port udp://127.0.0.1:" + port(2) + " --control-port udp://127.0.0.1:" + port(3) +
                            " --blue-port udp://127.0.0.1:" + port(4) + " --yellow-port udp://127.0.0.1:" + port(5),
                        &status);
  ASSERT_EQ(status, 0) << out;
  auto at = out.find("outcome=");
  ASSERT_NE(at, std::string::npos) << out;
  auto f = fields(out.substr(at, out.find('\n', at) - at));
  EXPECT_TRUE(kOutcomes.count(f["outcome"])) << out;
  EXPECT_LT(std::stod(f["duration"]), 30.0) << "the referee model ends the episode, not the cap";
  EXPECT_EQ(f["robot_control"], "0");
  EXPECT_LT(std::stod(f["moved"]), 0.2) << out;
  EXPECT_EQ(f["kicker"], "-1");
}

TEST(PipelineLiveKick, OutcomeComesBackAndOurRobotsMove) {
  if (!loopback_multicast_works()) GTEST_SKIP() << "multicast on 127.0.0.1 is unavailable here";
  const std::string tools = SSLKIT_TOOLS_DIR;
  const std::string build = tools.substr(0, tools.rfind('/'));
  char tmpl[] = "/tmp/live_kick_testXXXXXX";
  ASSERT_NE(::mkdtemp(tmpl), nullptr);
  const std::string records = std::string(tmpl) + "/plan.jsonl";
  // A port base apart from the script's default range and from other tests.
  const std::string cmd = "LIVE_KICK_PORT_BASE=" + std::to_string(46000 + (::getpid() % 300) * 10) + " " +
                          SSLKIT_SOURCE_DIR + "/scripts/live-kick.sh " + build +
                          " --seed 1 --timeout 25 --records " + records + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  int status = ::pclose(p);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;

  auto at = out.find("outcome=");
  ASSERT_NE(at, std::string::npos) << out;
  auto f = fields(out.substr(at, out.find('\n', at) - at));
  EXPECT_TRUE(kOutcomes.count(f["outcome"])) << out;
  EXPECT_EQ(f["team"], "blue");
  EXPECT_GT(std::stod(f["duration"]), 2.0) << "the episode starts with 2 s of STOP";
  // Our robots move only by the RobotControl packets the pipeline sent.
  EXPECT_GT(std::stoul(f["robot_control"]), 50u) << out;
  EXPECT_GT(std::stod(f["moved"]), 0.2) << out;

  // The planner saw the restart: it wrote plan records and non-zero commands.
  std::ifstream in(records);
  std::string line;
  int plans = 0, active = 0;
  // A command record with some robot told to drive or turn (a non-zero velocity).
  const std::regex nonzero(R"re("vel_(forward|left|angular)":-?(0\.0*[1-9]|[1-9]))re");
  while (std::getline(in, line)) {
    if (line.find("\"plan\"") != std::string::npos) ++plans;
    if (std::regex_search(line, nonzero)) ++active;
  }
  EXPECT_GT(plans, 0);
  EXPECT_GT(active, 10);
  std::remove(records.c_str());
  ::rmdir(tmpl);
}

}  // namespace
