// The real ssl-plan-freekick binary on a small stream: byte-identical output for the same input
// and seed, commands for every frame, plan records, and the error contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "fk_fixture.hpp"
#include "io/stream.hpp"
#include "plan/opponent.hpp"

using namespace sslkit;

namespace {

std::string tool() { return std::string(SSLKIT_TOOLS_DIR) + "/ssl-plan-freekick"; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int sh(const std::string& cmd) {
  int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// STOP (next: our free kick) for 0.5 s, then DIRECT_FREE_BLUE for 1.5 s; the world is static.
std::string write_input(const std::string& dir) {
  Field f = Field::division_b();
  plan::FkState s = fk_test::corner_state(f);
  Envelope ref;
  Referee* r = ref.mutable_referee();
  r->set_packet_timestamp(0);
  r->set_stage(Referee::NORMAL_FIRST_HALF);
  r->set_command(Referee::STOP);
  r->set_command_counter(1);
  r->set_command_timestamp(1000000000ull);
  r->set_next_command(Referee::DIRECT_FREE_BLUE);
  r->set_blue_team_on_positive_half(false);
  fk_test::fill_team_infos(*r, "t");
  std::string path = dir + "/in.jsonl";
  std::ofstream out(path);
  out << envelope_to_json(ref) << "\n";
  for (int k = 0; k < 120; ++k) {
    double t = 1000.0 + k / 60.0;
    if (k == 30) {
      r->set_command(Referee::DIRECT_FREE_BLUE);
      r->set_command_counter(2);
      r->set_command_timestamp(static_cast<std::uint64_t>(t * 1e6));
      r->clear_next_command();
      out << envelope_to_json(ref) << "\n";
    }
    Envelope w;
    w.set_t_ns(static_cast<std::int64_t>(t * 1e9));
    WorldState* ws = w.mutable_world();
    ws->set_t(t);
    auto* b = ws->add_balls();
    b->mutable_pos()->set_x(static_cast<float>(s.ball.x()));
    b->mutable_pos()->set_y(static_cast<float>(s.ball.y()));
    b->mutable_pos()->set_z(0);
    auto add = [&](const plan::Robot& rb, Team team) {
      auto* x = ws->add_robots();
      x->mutable_id()->set_id(rb.id);
      x->mutable_id()->set_team(team);
      x->mutable_pos()->set_x(static_cast<float>(rb.pos.x()));
      x->mutable_pos()->set_y(static_cast<float>(rb.pos.y()));
      x->set_orientation(static_cast<float>(rb.theta));
    };
    for (int i = 0; i < s.n_ours; ++i) add(s.ours[static_cast<std::size_t>(i)], BLUE);
    for (int j = 0; j < s.n_theirs; ++j) add(s.theirs[static_cast<std::size_t>(j)], YELLOW);
    out << envelope_to_json(w) << "\n";
  }
  return path;
}

std::string tmpdir() {
  char buf[] = "/tmp/plan_tool_XXXXXX";
  return mkdtemp(buf);
}

TEST(PlanTool, SameInputSameSeedByteIdenticalOutput) {
  std::string dir = tmpdir(), in = write_input(dir);
  std::string base = tool() + " --team blue --rules div-b --seed 4 --in " + in;
  ASSERT_EQ(sh(base + " -o " + dir + "/a.jsonl"), 0);
  ASSERT_EQ(sh(base + " -o " + dir + "/b.jsonl"), 0);
  std::string a = slurp(dir + "/a.jsonl"), b = slurp(dir + "/b.jsonl");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  // One commands envelope per world frame, and plan records.
  std::size_t commands = 0, plans = 0, pos = 0;
  while ((pos = a.find("\"commands\":{", pos)) != std::string::npos) ++commands, ++pos;
  pos = 0;
  while ((pos = a.find("\"plan\":{", pos)) != std::string::npos) ++plans, ++pos;
  EXPECT_EQ(commands, 120u);
  EXPECT_GE(plans, 1u);  // the routine stays locked during STOP: one record unless it changes
  // Without --opponent the shipped table for any opponent names the routine from this corner;
  // --opponent none leaves the choice to the search, which matches routines by zone.
  plan::OpponentConfig generic = plan::OpponentConfig::load(std::string(SSLKIT_SOURCE_DIR) + "/data/learned/default.json");
  std::vector<std::string> named = generic.zone_routines.at(plan::Zone::kCorner);  // or one for the set-up seen
  for (const auto& [formation, routines] : generic.formation_routines[plan::Zone::kCorner]) named.push_back(routines.at(0));
  const std::size_t at = a.find("\"routine\":\"");
  ASSERT_NE(at, std::string::npos);
  const std::string chosen = a.substr(at + 11, a.find('"', at + 11) - at - 11);
  EXPECT_NE(std::find(named.begin(), named.end(), chosen), named.end()) << chosen;
  ASSERT_EQ(sh(base + " --opponent none -o " + dir + "/n.jsonl"), 0);
  EXPECT_NE(slurp(dir + "/n.jsonl").find("\"routine\":\"corner-"), std::string::npos);
  // Binary output of the same run decodes to the same number of envelopes.
  ASSERT_EQ(sh(base + " --format pb -o " + dir + "/c.pb"), 0);
  EnvelopeReader r(dir + "/c.pb");
  Envelope e;
  std::size_t n = 0;
  while (r.next(e)) ++n;
  EXPECT_EQ(n, commands + plans);
}

TEST(PlanTool, ErrorsFollowTheContract) {
  std::string dir = tmpdir(), in = write_input(dir);
  {
    std::ofstream bad(dir + "/bad.json");
    bad << R"({"routines": [{"name": "x", "zone": "corner", "roles": [{"name": "a", "behavior": "fly", "target": {"x": 1, "y": 0}}]}]})";
  }
  std::string err = dir + "/err.txt";
  EXPECT_EQ(sh(tool() + " --team blue --in " + in + " --routines " + dir + "/bad.json -o /dev/null 2> " + err), 1);
  std::string msg = slurp(err);
  EXPECT_NE(msg.find("ssl-plan-freekick: error: unknown behavior 'fly'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("routine 'x' (#0): roles[0].behavior"), std::string::npos) << msg;
  EXPECT_EQ(sh(tool() + " --in " + in + " -o /dev/null 2> /dev/null"), 2);  // --team is required
  EXPECT_EQ(sh(tool() + " --team red -o /dev/null 2> /dev/null < /dev/null"), 2);
}

}  // namespace
