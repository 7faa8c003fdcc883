// Adapter between the shared radio codec (lib/radio/codec.hpp, the very same
// source ssl-radio uses) and the core's SI-unit Command / feedback state.
#pragma once

#include <cstddef>
#include <cstdint>

#include "radio/codec.hpp"
#include "types.hpp"

namespace fw {

struct LinkStats {
  std::uint32_t packets = 0;      // well-formed command packets
  std::uint32_t bad = 0;          // rejected (length, version, CRC, field)
  std::uint32_t for_us = 0;       // records addressed to this robot
  sslkit::radio::Status last_error = sslkit::radio::Status::Ok;
};

struct RxResult {
  bool for_us = false;
  Command cmd;
  std::uint8_t flags = 0;  // sslkit::radio::kFlag*
  std::uint8_t seq = 0;
};

// Decodes one air packet and picks this robot's record (id and team must
// match). Corrupt packets are counted and ignored.
RxResult decode_for_robot(const std::uint8_t* data, std::size_t n, std::uint8_t robot_id,
                          bool yellow, LinkStats& stats);

Command from_air(const sslkit::radio::Command& c, std::uint8_t seq);

}  // namespace fw
