// The 8-position mode switch on the controller board selects who the robot is.
// Bits 0-3: robot id 0..15. Bits 4-6: radio channel index 0..7, mapped to
// nRF24 RF channel kChannelBase + kChannelStep * index (2.4 GHz + ch MHz).
// Bit 7: team (1 = yellow, as the codec's team bit).
#pragma once

#include <cstdint>

namespace fw {

struct ModeConfig {
  std::uint8_t robot_id = 0;
  std::uint8_t channel_index = 0;
  std::uint8_t rf_channel = 0;  // nRF24 RF_CH register value, 0..125
  bool yellow = false;
};

inline constexpr std::uint8_t kChannelBase = 4;
inline constexpr std::uint8_t kChannelStep = 16;

constexpr ModeConfig decode_mode_switch(std::uint8_t bits) {
  ModeConfig m;
  m.robot_id = bits & 0x0F;
  m.channel_index = (bits >> 4) & 0x07;
  m.rf_channel = static_cast<std::uint8_t>(kChannelBase + kChannelStep * m.channel_index);
  m.yellow = (bits & 0x80) != 0;
  return m;
}

}  // namespace fw
