// Referee wire format (PROTOCOLS.md §3), bytes built by hand. Tags of fields >= 16
// take two bytes (e.g. field 16 length-delimited: (16 << 3 | 2) = 130 = 82 01).
// stage_time_left is sint64: zigzag maps -1000 to 1999 = cf 0f.
#include "proto/roundtrip.hpp"
#include "ssl_gc_referee_message.pb.h"

namespace sslkit {
namespace {
using test::decode_exact;

TEST(ProtoFixture, RefereeWithTeamsDesignatedPositionAndGameEvents) {
  auto r = decode_exact<Referee>(
      "08 e8 07"                      // 1 packet_timestamp = 1000 us
      "10 01"                         // 2 stage = NORMAL_FIRST_HALF
      "18 cf 0f"                      // 3 stage_time_left = -1000 us (sint64 zigzag 1999)
      "20 09"                         // 4 command = DIRECT_FREE_BLUE
      "28 05"                         // 5 command_counter = 5
      "30 84 07"                      // 6 command_timestamp = 900 us
      "3a 1d"                         // 7 yellow, 29 bytes
      "  0a 01 59"                    //   1 name = "Y"
      "  10 01"                       //   2 score = 1
      "  18 00"                       //   3 red_cards = 0
      "  22 04 e8 07 ac 02"           //   4 yellow_card_times, packed: [1000, 300] us
      "  28 02"                       //   5 yellow_cards = 2
      "  30 04"                       //   6 timeouts = 4
      "  38 ac 02"                    //   7 timeout_time = 300 us
      "  40 00"                       //   8 goalkeeper = 0
      "  60 01"                       //   12 can_place_ball = true
      "  68 0b"                       //   13 max_allowed_bots = 11
      "  98 01 01"                    //   19 hull_color = HULL_COLOR_DARK
      "42 10"                         // 8 blue, 16 bytes
      "  0a 01 42"                    //   1 name = "B"
      "  10 00 18 01 28 00 30 03"     //   2 score 0, 3 red_cards 1, 5 yellow_cards 0, 6 timeouts 3
      "  38 ac 02 40 07"              //   7 timeout_time 300, 8 goalkeeper 7
      "4a 0a 0d 00 00 c8 42 15 00 00 7a c3"  // 9 designated_position = (100, -250) mm
      "50 01"                         // 10 blue_team_on_positive_half = true
      "60 02"                         // 12 next_command = NORMAL_START
      "78 ff ff ff ff ff ff ff ff ff 01"  // 15 current_action_time_remaining = -1 (int64: 10 bytes)
      "82 01 22"                      // 16 game_events[0], 34 bytes
      "  c0 02 29"                    //   40 type = BOUNDARY_CROSSING (41)
      "  ca 02 02 47 43"              //   41 origin = "GC"
      "  da 02 0e"                    //   43 boundary_crossing (oneof number 43 != type 41), 14 bytes
      "    08 02"                     //     1 by_team = BLUE
      "    12 0a 0d 00 00 80 3f 15 00 00 00 40"  // 2 location = (1, 2) m
      "  88 03 e8 07"                 //   49 created_timestamp = 1000 us
      "  92 03 02 65 31"              //   50 id = "e1"
      "82 01 0f"                      // 16 game_events[1], 15 bytes
      "  ea 01 09"                    //   29 defender_too_close_to_kick_point (serialized before 40)
      "    08 01 10 04"               //     1 by_team = YELLOW, 2 by_bot = 4
      "    25 00 00 80 3e"            //     4 distance = 0.25 m
      "  c0 02 1d"                    //   40 type = DEFENDER_TOO_CLOSE_TO_KICK_POINT (29)
      "8a 01 10"                      // 17 game_event_proposals[0], 16 bytes
      "  0a 09"                       //   1 game_events[0], 9 bytes
      "    42 04 08 02 30 01"         //     8 goal: 1 by_team = BLUE, 6 kicking_team = YELLOW
      "    c0 02 08"                  //     40 type = GOAL
      "  10 01"                       //   2 accepted = true
      "  1a 01 70"                    //   3 id = "p"
      "92 01 02 67 63"                // 18 source_identifier = "gc"
      "98 01 03"                      // 19 match_type = FRIENDLY
      "a2 01 02 68 69");              // 20 status_message = "hi"
  EXPECT_EQ(r.packet_timestamp(), 1000u);
  EXPECT_EQ(r.stage(), Referee::NORMAL_FIRST_HALF);
  EXPECT_EQ(r.stage_time_left(), -1000);
  EXPECT_EQ(r.command(), Referee::DIRECT_FREE_BLUE);
  EXPECT_EQ(r.command_counter(), 5u);
  EXPECT_EQ(r.yellow().name(), "Y");
  ASSERT_EQ(r.yellow().yellow_card_times_size(), 2);
  EXPECT_EQ(r.yellow().yellow_card_times(0), 1000u);
  EXPECT_EQ(r.yellow().yellow_card_times(1), 300u);
  EXPECT_EQ(r.yellow().hull_color(), HULL_COLOR_DARK);
  EXPECT_EQ(r.yellow().max_allowed_bots(), 11u);
  EXPECT_EQ(r.blue().goalkeeper(), 7u);
  EXPECT_EQ(r.blue().red_cards(), 1u);
  EXPECT_FALSE(r.blue().has_can_place_ball());
  EXPECT_EQ(r.designated_position().x(), 100.0f);
  EXPECT_EQ(r.designated_position().y(), -250.0f);
  EXPECT_TRUE(r.blue_team_on_positive_half());
  EXPECT_EQ(r.next_command(), Referee::NORMAL_START);
  EXPECT_EQ(r.current_action_time_remaining(), -1);
  ASSERT_EQ(r.game_events_size(), 2);
  const auto& e0 = r.game_events(0);
  EXPECT_EQ(e0.type(), GameEvent::BOUNDARY_CROSSING);
  EXPECT_EQ(e0.event_case(), GameEvent::kBoundaryCrossing);
  EXPECT_EQ(e0.boundary_crossing().by_team(), BLUE);
  EXPECT_EQ(e0.boundary_crossing().location().y(), 2.0f);
  EXPECT_EQ(e0.origin(0), "GC");
  EXPECT_EQ(e0.id(), "e1");
  // The trap: the enum value and the oneof field number differ for this event.
  EXPECT_EQ(static_cast<int>(GameEvent::BOUNDARY_CROSSING), 41);
  EXPECT_EQ(GameEvent::descriptor()->FindFieldByName("boundary_crossing")->number(), 43);
  const auto& e1 = r.game_events(1);
  EXPECT_EQ(e1.type(), GameEvent::DEFENDER_TOO_CLOSE_TO_KICK_POINT);
  EXPECT_EQ(e1.defender_too_close_to_kick_point().by_bot(), 4u);
  EXPECT_EQ(e1.defender_too_close_to_kick_point().distance(), 0.25f);
  ASSERT_EQ(r.game_event_proposals_size(), 1);
  EXPECT_TRUE(r.game_event_proposals(0).accepted());
  EXPECT_EQ(r.game_event_proposals(0).game_events(0).goal().kicking_team(), YELLOW);
  EXPECT_EQ(r.source_identifier(), "gc");
  EXPECT_EQ(r.match_type(), FRIENDLY);
  EXPECT_EQ(r.status_message(), "hi");
}

TEST(ProtoFixture, OldRefboxSint32StageTimeLeftReadsTheSame) {
  // The old refbox's sint32 -1000 is the same zigzag varint as sint64 -1000.
  Referee r;
  r.set_stage_time_left(-1000);
  std::string bytes;
  r.SerializePartialToString(&bytes);
  EXPECT_EQ(test::hex(bytes), "18 cf 0f");
  r.set_stage_time_left(-2147483648LL);  // sint32 minimum: zigzag 4294967295
  r.SerializePartialToString(&bytes);
  EXPECT_EQ(test::hex(bytes), "18 ff ff ff ff 0f");
}

TEST(ProtoFixture, GameEventOneofNumbersThatDifferFromTypes) {
  // PROTOCOLS.md §3: map by table, never by assuming equality.
  const struct {
    const char* field;
    int number;
    GameEvent::Type type;
  } table[] = {{"boundary_crossing", 43, GameEvent::BOUNDARY_CROSSING}, {"invalid_goal", 44, GameEvent::INVALID_GOAL}};
  for (const auto& t : table) {
    const auto* f = GameEvent::descriptor()->FindFieldByName(t.field);
    ASSERT_NE(f, nullptr) << t.field;
    EXPECT_EQ(f->number(), t.number) << t.field;
    EXPECT_NE(f->number(), static_cast<int>(t.type)) << t.field;
  }
  EXPECT_EQ(static_cast<int>(GameEvent::INVALID_GOAL), 42);
  EXPECT_EQ(static_cast<int>(GameEvent::BOT_DROPPED_PARTS), 47);
  EXPECT_EQ(static_cast<int>(GameEvent::EXCESSIVE_BOT_SUBSTITUTION), 48);
  EXPECT_EQ(static_cast<int>(GameEvent::EMERGENCY_STOP), 45);
}

}  // namespace
}  // namespace sslkit
