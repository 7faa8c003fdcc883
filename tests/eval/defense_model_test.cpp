#include "eval/defense_model.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "core/error.hpp"

namespace sslkit::eval {
namespace {

TEST(EvalDefenseModel, FiveBuiltinsLoadAndMatchTheDataFiles) {
  auto names = builtin_model_names();
  ASSERT_EQ(names.size(), 5u);
  EXPECT_EQ(names, (std::vector<std::string>{"aggressive-blocker", "deep-goalie", "man-marking", "wall-heavy", "zonal"}));
  auto opps = load_opponents({});
  ASSERT_EQ(opps.size(), 5u);
  auto dir = load_opponents({std::string(SSLKIT_SOURCE_DIR) + "/data/defense-models"});
  ASSERT_EQ(dir.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(opps[i].name, names[i]);
    EXPECT_EQ(opps[i].source, "builtin:" + names[i]);
    // The compiled-in text is the data file: same content, same hash.
    EXPECT_EQ(opps[i].hash, dir[i].hash) << names[i];
    EXPECT_EQ(defense_model_of(opps[i]).rules, "2017");
  }
  EXPECT_EQ(load_opponents({"builtin:zonal"})[0].name, "zonal");
  EXPECT_THROW(load_opponents({"builtin:nope"}), UsageError);
  EXPECT_THROW(load_opponents({"builtin", "builtin:zonal"}), UsageError);  // duplicate name
}

// Distinct styles: no two built-ins share the same family structure, and every
// one fields a full team of six legal positions on the 2017 field.
TEST(EvalDefenseModel, BuiltinsAreDistinctAndFieldSixLegalRobots) {
  RuleSet rules = RuleSet::rules_2017();
  std::set<std::string> structures;
  for (const auto& o : load_opponents({})) {
    const auto& d = defense_model_of(o).defense;
    structures.insert(std::to_string(d.blockers.size()) + "/" + std::to_string(d.wall.count) + "/" +
                      std::to_string(d.marking.count) + "/" + std::to_string(d.zonal.size()) + "/" +
                      std::to_string(d.goalie.depth));
    for (Vec2 ball : {Vec2(-2.5, 1.5), Vec2(-3.8, 2.6), Vec2(-1.0, -2.7), Vec2(1.5, 0.5)}) {
      plan::DefenseInput in;
      in.ball = ball;
      in.field = rules.field;
      in.attackers = {ball + Vec2(0.1, 0), {-2.8, 0.4}, {-2.6, -0.9}, {-1.5, 1.8}, {-0.5, -1.5}};
      auto pos = plan::defense_positions(d, in, rules.robots_per_team);
      ASSERT_EQ(pos.size(), 6u) << o.name;
      for (const auto& p : pos) {
        EXPECT_GE((p.pos - ball).norm(), rules.defender_distance) << o.name;
        EXPECT_TRUE(rules.field.in_field(p.pos)) << o.name;
      }
    }
  }
  EXPECT_EQ(structures.size(), 5u);
}

TEST(EvalDefenseModel, BadFilesAreRejectedWithTheField) {
  auto dir = std::filesystem::temp_directory_path() / ("sslkit-dm-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::string p = (dir / name).string();
    std::ofstream(p) << text;
    return p;
  };
  auto expect = [](const std::string& path, const std::string& needle) {
    try {
      load_opponents({path});
      ADD_FAILURE() << "accepted " << path;
    } catch (const Error& e) {
      EXPECT_NE(e.message().find(needle), std::string::npos) << e.message();
    }
  };
  expect(write("a.json", "{"), "invalid JSON");
  expect(write("b.json", R"({"name": "x", "defense": {}})"), "sslkit_defense_model");
  expect(write("c.json", R"({"sslkit_defense_model": 1, "name": "Bad Name", "defense": {}})"), "name");
  expect(write("d.json", R"({"sslkit_defense_model": 1, "name": "x"})"), "defense");
  expect(write("e.json", R"({"sslkit_defense_model": 1, "name": "x", "defense": {"wall": {"count": 40}}})"), "wall");
  expect(write("f.json", R"({"sslkit_defense_model": 1, "name": "x", "colour": 1, "defense": {}})"), "unknown field");
  expect(write("g.json", R"({"sslkit_defense_model": 1, "name": "x", "rules": "1999", "defense": {}})"), "rules");
  expect((dir / "missing.json").string(), "cannot open");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  expect(dir.string(), "no *.json");
  std::filesystem::remove_all(dir);
}

TEST(EvalDefenseModel, SaveAndReloadRoundTrip) {
  auto opp = load_opponents({"builtin:deep-goalie"})[0];
  DefenseModel m = defense_model_of(opp);
  m.name = "copy";
  auto path = (std::filesystem::temp_directory_path() / ("sslkit-dm-save-" + std::to_string(::getpid()) + ".json")).string();
  save_defense_model(m, path);
  auto back = load_opponents({path})[0];
  EXPECT_EQ(defense_model_of(back).to_json(), m.to_json());
  EXPECT_EQ(defense_model_of(back).defense.wall.count, 3);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sslkit::eval
