#include <gtest/gtest.h>

#include "logcut/cutter.hpp"
#include "logcut/merge.hpp"
#include "logcut/wire.hpp"
#include "match.hpp"

namespace sslkit::logcut {
namespace {
using namespace test;

bool is_geometry(const LogRecord& r) { return r.type == 4 && scan_vision(r.payload).has_geometry; }

int command_of(const LogRecord& r) {
  Referee m;
  EXPECT_TRUE(m.ParseFromString(r.payload));
  return m.command();
}

// Every record of a segment lies in [lo, hi] except a leading geometry packet,
// which must be older than lo.
void expect_segment(const std::vector<LogRecord>& seg, std::int64_t lo, std::int64_t hi) {
  ASSERT_FALSE(seg.empty());
  std::size_t i = 0;
  if (is_geometry(seg[0]) && seg[0].t_ns < lo) ++i;
  for (; i < seg.size(); ++i) {
    EXPECT_GE(seg[i].t_ns, lo) << i;
    EXPECT_LE(seg[i].t_ns, hi) << i;
  }
  for (std::size_t k = 1; k < seg.size(); ++k) EXPECT_LE(seg[k - 1].t_ns, seg[k].t_ns);
}

std::size_t count_in(const std::vector<Item>& items, std::int64_t lo, std::int64_t hi) {
  std::size_t n = 0;
  for (const auto& i : items) n += i.rec.t_ns >= lo && i.rec.t_ns <= hi;
  return n;
}

TEST(LogcutCutter, FromToRelativeStartsWithLatestGeometry) {
  auto items = match();
  CutOptions o;
  o.from = parse_time_spec("+5s");
  o.to = parse_time_spec("+7.5s");
  auto c = run_cut(items, o);
  ASSERT_EQ(c.segments.size(), 1u);
  const auto& seg = c.segments[0];
  // Latest geometry before 5 s is the one at 3.002 s.
  ASSERT_TRUE(is_geometry(seg[0]));
  EXPECT_EQ(seg[0].t_ns, at(3.002));
  expect_segment(seg, at(5), at(7.5));
  EXPECT_EQ(seg.size(), count_in(items, at(5), at(7.5)) + 1);
}

TEST(LogcutCutter, FromToAbsoluteAndEarlyStop) {
  auto items = match();
  CutOptions o;
  o.from = TimeSpec{false, at(1)};
  o.to = TimeSpec{false, at(2)};
  Collect c;
  Cutter cut(o, c);
  std::size_t fed = 0;
  Lender lender;
  for (auto& i : items) {
    cut.push(lender.lend(i));
    ++fed;
    if (cut.done()) break;
  }
  cut.finish();
  ASSERT_EQ(c.segments.size(), 1u);
  expect_segment(c.segments[0], at(1), at(2));
  // It stopped reading about 1 s (the slack) after --to, not at the end.
  EXPECT_LT(fed, count_in(items, at(0), at(3.1)));
  EXPECT_GT(fed, count_in(items, at(0), at(2.9)));
}

TEST(LogcutCutter, CommandWithBeforeAndAfter) {
  auto items = match();
  CutOptions o;
  o.commands = parse_command_list("DIRECT_FREE_YELLOW");
  o.before_ns = 1 * kS;
  o.after_ns = 2 * kS;
  auto c = run_cut(items, o);
  ASSERT_EQ(c.segments.size(), 2u);
  // Triggers at the first referee message with the new command: 8.001 s and 26.001 s.
  expect_segment(c.segments[0], at(7.001), at(10.001));
  expect_segment(c.segments[1], at(25.001), at(28.001));
  EXPECT_EQ(c.segments[0].size(), count_in(items, at(7.001), at(10.001)) + 1);
  EXPECT_EQ(c.segments[0].front().t_ns, at(6.002));  // geometry
  // The look-behind really reached back: the first non-geometry record is at 7.001 s or just after.
  EXPECT_LT(c.segments[0][1].t_ns, at(7.01));
}

TEST(LogcutCutter, CommandUntilNextCommand) {
  auto items = match();
  CutOptions o;
  o.commands = parse_command_list("DIRECT_FREE");
  o.until = parse_command_list("STOP");
  auto c = run_cut(items, o);
  ASSERT_EQ(c.segments.size(), 4u);
  const double starts[] = {8.001, 12.001, 22.001, 26.001};
  for (int k = 0; k < 4; ++k) {
    expect_segment(c.segments[k], at(starts[k]), at(starts[k] + 2));
    // Ends with the referee message that brought the STOP.
    const auto& last = c.segments[k].back();
    EXPECT_EQ(last.type, 3);
    EXPECT_EQ(command_of(last), Referee::STOP);
    EXPECT_EQ(last.t_ns, at(starts[k] + 2));
  }
}

TEST(LogcutCutter, CommandUntilWithAfterPadding) {
  auto items = match();
  CutOptions o;
  o.commands = parse_command_list("DIRECT_FREE_BLUE");
  o.until = parse_command_list("STOP");
  o.before_ns = 500 * kMs;
  o.after_ns = 300 * kMs;
  auto c = run_cut(items, o);
  ASSERT_EQ(c.segments.size(), 2u);
  expect_segment(c.segments[0], at(11.501), at(14.301));
  EXPECT_EQ(c.segments[0].size(), count_in(items, at(11.501), at(14.301)) + 1);
}

TEST(LogcutCutter, CommandWithoutEndRunsToNextCommand) {
  auto items = match();
  CutOptions o;
  o.commands = parse_command_list("PREPARE_KICKOFF_YELLOW");
  auto c = run_cut(items, o);
  ASSERT_EQ(c.segments.size(), 1u);
  expect_segment(c.segments[0], at(2.001), at(3.001));
  EXPECT_EQ(command_of(c.segments[0].back()), Referee::NORMAL_START);
}

TEST(LogcutCutter, OverlappingWindowsMerge) {
  auto items = match();
  CutOptions o;
  o.commands = parse_command_list("DIRECT_FREE");
  o.before_ns = 3 * kS;
  o.after_ns = 3 * kS;
  auto c = run_cut(items, o);
  ASSERT_EQ(c.segments.size(), 2u);
  expect_segment(c.segments[0], at(5.001), at(15.001));
  expect_segment(c.segments[1], at(19.001), at(29.001));
  EXPECT_EQ(c.segments[0].size(), count_in(items, at(5.001), at(15.001)) + 1);
}

TEST(LogcutCutter, TeamFollowsColourChange) {
  auto items = match();
  CutOptions o;
  o.commands = parse_command_list("DIRECT_FREE");
  o.until = parse_command_list("STOP");
  o.team = "yellows";  // case-insensitive; plays yellow, then blue after 20 s
  auto c = run_cut(items, o);
  ASSERT_EQ(c.segments.size(), 2u);
  expect_segment(c.segments[0], at(8.001), at(10.001));
  expect_segment(c.segments[1], at(22.001), at(24.001));
  // The other team's free kicks.
  o.team = "Blues";
  auto b = run_cut(items, o);
  ASSERT_EQ(b.segments.size(), 2u);
  expect_segment(b.segments[0], at(12.001), at(14.001));
  expect_segment(b.segments[1], at(26.001), at(28.001));
  // A team that never plays: nothing.
  o.team = "Nobody";
  EXPECT_TRUE(run_cut(items, o).segments.empty());
}

TEST(LogcutCutter, StageFilter) {
  auto items = match();
  CutOptions o;
  o.stages = parse_stage_list("NORMAL_HALF_TIME");
  auto c = run_cut(items, o);
  ASSERT_EQ(c.segments.size(), 1u);
  expect_segment(c.segments[0], at(18.001), at(20.000));
  o.stages = parse_stage_list("NORMAL_FIRST_HALF,NORMAL_SECOND_HALF");
  EXPECT_EQ(run_cut(items, o).segments.size(), 2u);
}

TEST(LogcutCutter, TypeFilterAndNoGeometryWhenVisionExcluded) {
  auto items = match();
  CutOptions o;
  o.kinds = parse_kind_list("referee");
  o.from = parse_time_spec("+5s");
  auto c = run_cut(items, o);
  ASSERT_EQ(c.segments.size(), 1u);
  for (const auto& r : c.segments[0]) EXPECT_EQ(r.type, 3);
  EXPECT_EQ(c.segments[0].size(), 250u);  // 10 Hz from 5.001 s to 29.901 s
}

TEST(LogcutCutter, CameraFilterKeepsGeometry) {
  auto items = match(6);
  CutOptions o;
  o.cameras = {2};
  auto c = run_cut(items, o);
  ASSERT_EQ(c.segments.size(), 1u);
  std::size_t geom = 0, cam2 = 0, ref = 0;
  for (const auto& r : c.segments[0]) {
    if (r.type == 3) {
      ++ref;
      continue;
    }
    auto s = scan_vision(r.payload);
    if (s.has_geometry) ++geom;
    else {
      EXPECT_EQ(s.camera_id, 2u);
      ++cam2;
    }
  }
  EXPECT_EQ(geom, 2u);
  EXPECT_EQ(cam2, 300u);
  EXPECT_EQ(ref, 60u);
}

TEST(LogcutCutter, GeometryOncePerFileOrOncePerSplitFile) {
  auto items = match();
  CutOptions o;
  o.commands = parse_command_list("DIRECT_FREE");
  o.until = parse_command_list("STOP");
  auto one = run_cut(items, o);
  ASSERT_EQ(one.segments.size(), 4u);
  // Segment 1 (8-10 s) gets the 6.002 s geometry and holds the 9.002 s one, so
  // segment 2 (12-14 s) needs none; segments 3 and 4 get 21.002 s and 24.002 s.
  EXPECT_EQ(one.segments[0][0].t_ns, at(6.002));
  EXPECT_FALSE(is_geometry(one.segments[1][0]));
  EXPECT_EQ(one.segments[2][0].t_ns, at(21.002));
  EXPECT_EQ(one.segments[3][0].t_ns, at(24.002));
  o.split = true;
  auto split = run_cut(items, o);
  ASSERT_EQ(split.segments.size(), 4u);
  for (const auto& s : split.segments) EXPECT_TRUE(is_geometry(s[0]));
  EXPECT_EQ(split.segments[1][0].t_ns, at(9.002));
}

TEST(LogcutCutter, LookBehindIsCapped) {
  auto items = match();
  CutOptions o;
  o.commands = parse_command_list("DIRECT_FREE_YELLOW");
  o.before_ns = 5 * kS;
  o.after_ns = 0;
  o.lookbehind_cap_bytes = 20000;  // a few hundred records
  Collect c;
  Cutter cut(o, c);
  Lender lender;
  for (auto& i : items) cut.push(lender.lend(i));
  cut.finish();
  EXPECT_TRUE(cut.stats().lookbehind_truncated);
  ASSERT_EQ(c.segments.size(), 2u);
  // Less than 5 s reached back, but the segment is still contiguous up to the trigger.
  EXPECT_GT(c.segments[0][1].t_ns, at(3.001));
  EXPECT_EQ(c.segments[0].back().t_ns, at(8.001));
}

TEST(LogcutCutter, IndexRecordsAreDropped) {
  std::vector<Item> items = {vision(kT0, 0), referee(kT0 + kMs, Ref{}), make_item(0, 6, "xINDEXED")};
  Collect c;
  Cutter cut(CutOptions{}, c);
  for (auto& i : items) cut.push(i);
  cut.finish();
  ASSERT_EQ(c.segments.size(), 1u);
  EXPECT_EQ(c.segments[0].size(), 2u);
  EXPECT_EQ(cut.stats().index_dropped, 1u);
}

// Records of a cut, as the items a second cut reads.
std::vector<Item> as_items(const Collect& c) {
  std::vector<Item> out;
  for (const auto& r : c.all()) out.push_back(make_item(r.t_ns, r.type, r.payload));
  return out;
}

void expect_same(const std::vector<LogRecord>& a, const std::vector<LogRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t_ns, b[i].t_ns) << i;
    EXPECT_EQ(a[i].type, b[i].type) << i;
    EXPECT_EQ(a[i].payload, b[i].payload) << i;
  }
}

TEST(LogcutCutter, CutOfACutEqualsDirectCut) {
  auto items = match();
  CutOptions window;
  window.from = TimeSpec{false, at(4)};
  window.to = TimeSpec{false, at(27)};
  CutOptions cmd;
  cmd.commands = parse_command_list("DIRECT_FREE");
  cmd.until = parse_command_list("STOP");
  cmd.before_ns = 1 * kS;
  cmd.kinds = parse_kind_list("vision,referee");
  CutOptions both = cmd;
  both.from = window.from;
  both.to = window.to;
  auto direct = run_cut(items, both);
  auto twice = run_cut(as_items(run_cut(items, window)), cmd);
  expect_same(twice.all(), direct.all());
  // And the other way round: command first, then the time window.
  auto other = run_cut(as_items(run_cut(items, cmd)), window);
  expect_same(other.all(), direct.all());
  // Idempotent: cutting a cut again with the same options changes nothing.
  auto again = run_cut(as_items(direct), both);
  expect_same(again.all(), direct.all());
}

// Lends its items like a reader (see Lender): a merge that holds a borrow past
// the source's next call sees garbage.
struct VectorSource : ItemSource {
  std::vector<Item> items;
  std::size_t pos = 0;
  Lender lender;
  bool next(Item& out) override {
    if (pos >= items.size()) {
      lender.scribble();
      return false;
    }
    lender.lend(items[pos++], out);
    return true;
  }
};

TEST(LogcutMerge, TimeOrderStableTiesByInputOrder) {
  VectorSource a, b, c;
  a.items = {vision(10, 0), vision(20, 0), vision(20, 1), vision(40, 0)};
  b.items = {vision(5, 2), vision(20, 2), vision(50, 2)};
  c.items = {};
  Merger m({&a, &b, &c});
  Item it;
  std::vector<std::pair<std::int64_t, int>> got;
  std::vector<std::uint32_t> cams;
  while (m.next(it)) {
    got.emplace_back(it.rec.t_ns, it.input);
    cams.push_back(scan_vision(it.payload()).camera_id);
  }
  std::vector<std::pair<std::int64_t, int>> want = {{5, 1}, {10, 0}, {20, 0}, {20, 0}, {20, 1}, {40, 0}, {50, 1}};
  EXPECT_EQ(got, want);
  EXPECT_EQ(cams, (std::vector<std::uint32_t>{2, 0, 0, 1, 2, 0, 2}));
}

TEST(LogcutMerge, MergedHalvesCutLikeTheWhole) {
  auto items = match(12);
  VectorSource vis, ref;
  for (const auto& i : items) (i.rec.type == 3 ? ref : vis).items.push_back(i);
  Merger m({&vis, &ref});
  CutOptions o;
  o.commands = parse_command_list("DIRECT_FREE_YELLOW");
  o.before_ns = 1 * kS;
  o.until = parse_command_list("STOP");
  Collect merged;
  Cutter cut(o, merged);
  Item it;
  while (m.next(it)) cut.push(it);
  cut.finish();
  // Referee messages are 1 ms after frames, never tied, so the merge restores the order.
  expect_same(merged.all(), run_cut(items, o).all());
}

}  // namespace
}  // namespace sslkit::logcut
