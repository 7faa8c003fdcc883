#pragma once
// Just enough of the protobuf wire format to classify vision packets without
// parsing them: a cut of a 1 GB log must not build a message per record.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace sslkit::logcut {

struct VisionScan {
  bool ok = false;             // the bytes are a well-formed message
  bool has_detection = false;  // wrapper field 1
  bool has_geometry = false;   // wrapper field 2
  std::uint32_t camera_id = 0;     // detection field 4
  double t_capture = 0;            // detection field 2 [s]
  std::uint32_t balls = 0;         // number of detection field 5 entries
};

// Scans an SSL_WrapperPacket (log type 4) or a legacy wrapper (type 2): both have
// detection = 1 and geometry = 2.
// detection_fields = false looks at the top level only (geometry or not, faster).
VisionScan scan_vision(std::string_view payload, bool detection_fields = true);

// scan_vision(payload, false) reduced to `ok && has_geometry`, with the usual
// packet (one detection field, tag 0x0A, filling the payload) answered inline:
// the cutter asks this of every vision record to follow the latest geometry.
inline bool vision_has_geometry(std::string_view payload) {
  const auto* b = reinterpret_cast<const unsigned char*>(payload.data());
  const std::size_t n = payload.size();
  if (n >= 2 && b[0] == 0x0A) {
    std::size_t len = 0;
    // A length needs at most 5 varint bytes (payloads are < 2 GiB).
    for (std::size_t i = 1; i < n && i <= 5; ++i) {
      len |= static_cast<std::size_t>(b[i] & 0x7f) << (7 * (i - 1));
      if (!(b[i] & 0x80)) {
        if (len == n - i - 1) return false;  // exactly one detection field
        break;
      }
    }
  }
  const VisionScan s = scan_vision(payload, false);
  return s.ok && s.has_geometry;
}

struct RefereeScan {
  bool ok = false;  // well-formed, with a command or a stage
  bool has_command = false, has_stage = false;
  int stage = 0;
  int command = 0;
  std::uint32_t command_counter = 0;
  std::string_view yellow_name, blue_name;  // views into the payload
  std::uint32_t yellow_score = 0, blue_score = 0;
};

// The fields of a Referee message that the cutter and `info` follow (stage 2,
// command 4, command_counter 5, yellow/blue 7/8 with name 1 and score 2), without
// building the message: referee messages come at ~60 Hz in every log.
RefereeScan scan_referee(std::string_view payload);

}  // namespace sslkit::logcut
