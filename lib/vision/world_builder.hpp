#pragma once
// Turns a fusion snapshot into the two output formats: our WorldState envelope
// payload (SI units, docs/STREAM.md) and the league's TrackerWrapperPacket with
// every field filled (visibility, kicked_ball with stop_pos/stop_timestamp,
// capabilities, all balls), so autorefs and other teams' tools can consume it.
// No NaN can leave through here: every value is checked on the way out.
#include <optional>
#include <string>

#include "geom/field.hpp"
#include "model/ball_model.hpp"
#include "vision/vision_filter.hpp"

class TrackerWrapperPacket;
namespace sslkit {
class WorldState;
}

namespace sslkit::vision {

struct WorldBuilderOptions {
  double dribbler_reach = 0.035;  // ball this close to the robot's front: has_ball [m]
  bool include_field = true;      // copy the field geometry into every WorldState
};

void build_world_state(const Snapshot& s, const std::optional<Field>& field, const BallParams& model,
                       const WorldBuilderOptions& o, WorldState* out);

// uuid: random and constant per run (the protocol asks for it).
void build_tracker_packet(const Snapshot& s, const std::string& uuid, const std::string& source_name,
                          TrackerWrapperPacket* out);

// A fresh random uuid (RFC 4122 version 4 text), from the seed given.
std::string make_uuid(std::uint64_t seed);

}  // namespace sslkit::vision
