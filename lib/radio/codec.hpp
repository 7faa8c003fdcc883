#pragma once
// Radio frame codec shared by ssl-radio (host) and the robot firmware (STM32F407).
//
// Freestanding C++17: no heap, no exceptions, no RTTI, no iostream; only <cstdint>,
// <cstddef> and <cstring>. The firmware compiles this header and codec.cpp unchanged
// (with -I lib), so keep it that way.
//
// Air format (nRF24L01+-class transceiver, static 32-byte payload), version 1:
//
//   Command packet, base station -> robots, broadcast, exactly 32 bytes:
//     byte  0      version (kVersion = 1)
//     byte  1      seq: cycle sequence number, u8, +1 per send cycle (wraps)
//     byte  2      bits 0-1 count n (0..3 robot records in this packet)
//                  bits 2-4 packet index within the cycle (0..7)
//                  bit  5   last packet of the cycle
//                  bit  6   reserved, 0
//                  bit  7   team (1 = yellow, 0 = blue)
//     bytes 3-29   3 robot records of 9 bytes; records n..2 are all zero
//     bytes 30-31  CRC-16/CCITT-FALSE of bytes 0-29, big-endian
//
//   Robot record (9 bytes, multi-byte fields little-endian):
//     byte 0     bits 0-3 robot id (0..15), bit 4 kick mode (1 = chip),
//                bits 5-6 trigger (0 off, 1 now, 2 on IR barrier; 3 invalid), bit 7 charge enable
//     bytes 1-2  vx    int16  mm/s    forward, robot frame
//     bytes 3-4  vy    int16  mm/s    left, robot frame
//     bytes 5-6  omega int16  mrad/s  counter-clockwise
//     byte 7     kick speed u8, 0.05 m/s per LSB (0..12.75 m/s, 3-D ball speed)
//     byte 8     bits 0-4 dribbler 0..31 (31 = full speed), bits 5-7 flags (kFlag*)
//
//   Feedback packet, robot -> base station, exactly 18 bytes:
//     byte  0      version
//     byte  1      bits 0-3 robot id, bit 4 team (1 = yellow), bit 5 ball in IR barrier,
//                  bit 6 kicker ready (capacitor charged), bit 7 dribbler has ball contact
//     byte  2      last seq: `seq` of the last command packet this robot applied
//     byte  3      battery u8, 0.1 V per LSB (0..25.5 V)
//     byte  4      capacitor u8, 1 V per LSB (0..255 V)
//     bytes 5-6    error flags u16 little-endian (kErr*)
//     bytes 7-14   wheel speeds 4 x int16 little-endian, 0.01 rad/s per LSB,
//                  front-right, back-right, back-left, front-left
//     byte  15     rx count: valid command records for this robot received since boot, mod 256
//     bytes 16-17  CRC-16/CCITT-FALSE of bytes 0-15, big-endian
//
// Serving 11 robots per cycle: 3 records per packet, so ceil(11 / 3) = 4 packets per cycle
// (3 + 3 + 3 + 2). At 2 Mbit/s one 32-byte packet is (1 preamble + 5 address + 32 + 2 CRC) * 8
// + 9 = 329 bits = 165 us on air, about 300 us with the 130 us TX settling. Each robot with
// kFlagFeedback answers after the packet carrying its record, in record order (slot k starts
// k * 250 us after the packet; an 18-byte reply is 105 us on air + 130 us turnaround). One
// packet with its 3 replies takes about 1.05 ms, a whole cycle for 11 robots about 4.2 ms:
// 25 % of a 60 Hz cycle (16.7 ms), 84 % of a 200 Hz cycle (5 ms), the highest rate allowed.
//
// Integrity: CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no xor-out) has a
// Hamming distance of 4 for messages up to 32751 bits, so every 1-, 2- and 3-bit error in a
// 30-byte body is detected, and a 16-bit check lets 1 in 65536 random corruptions through
// (a CRC-8 would let 1 in 256 through). The nRF24 hardware CRC only covers the air hop; ours
// is end to end, across the host's serial link and the base station's SPI.
//
// Serial link host <-> base station: each packet is COBS-encoded between two 0x00 delimiters. The
// base station forwards command packets to the air and feedback packets back, unchanged.
#include <cstddef>
#include <cstdint>

namespace sslkit::radio {

constexpr std::uint8_t kVersion = 1;
constexpr std::size_t kCommandFrameSize = 32;   // = nRF24L01+ maximum payload
constexpr std::size_t kFeedbackFrameSize = 18;
constexpr std::size_t kRobotsPerPacket = 3;
constexpr std::size_t kRecordSize = 9;
constexpr std::size_t kMaxPacketsPerCycle = 8;  // 3 bits of packet index
constexpr std::uint8_t kMaxRobotId = 15;

// Fixed-point scales (value on the air = SI value * scale, rounded, saturated).
constexpr float kVelocityScale = 1000.0f;     // m/s -> mm/s
constexpr float kAngularScale = 1000.0f;      // rad/s -> mrad/s
constexpr float kKickSpeedLsb = 0.05f;        // m/s per LSB
constexpr std::uint8_t kDribblerMax = 31;     // full speed
constexpr float kBatteryLsb = 0.1f;           // V per LSB
constexpr float kCapacitorLsb = 1.0f;         // V per LSB
constexpr float kWheelSpeedLsb = 0.01f;       // rad/s per LSB

enum class Trigger : std::uint8_t { Off = 0, Now = 1, OnBarrier = 2 };
enum class KickMode : std::uint8_t { Flat = 0, Chip = 1 };

// Per-robot command flags (record byte 8, bits 5-7).
constexpr std::uint8_t kFlagFeedback = 1u << 0;  // answer with a feedback packet
constexpr std::uint8_t kFlagStop = 1u << 1;      // safe stop: brake, disarm kicker (host exits)
constexpr std::uint8_t kFlagTimeout = 1u << 2;   // host zeroed the command: it is older than the timeout
constexpr std::uint8_t kFlagsMask = 0x07;

// Feedback error flags.
constexpr std::uint16_t kErrMotor0 = 1u << 0;   // wheel motors FR, BR, BL, FL: bits 0-3
constexpr std::uint16_t kErrDribbler = 1u << 4;
constexpr std::uint16_t kErrKicker = 1u << 5;      // charge timeout, coil damage
constexpr std::uint16_t kErrBarrier = 1u << 6;     // IR barrier broken / blocked
constexpr std::uint16_t kErrEncoder = 1u << 7;
constexpr std::uint16_t kErrBattery = 1u << 8;     // undervoltage
constexpr std::uint16_t kErrTemperature = 1u << 9;
constexpr std::uint16_t kErrWatchdog = 1u << 10;   // robot stopped: no valid command for its timeout

// One robot's command, in air units.
struct Command {
  std::uint8_t id = 0;                 // 0..15
  KickMode kick_mode = KickMode::Flat;
  Trigger trigger = Trigger::Off;
  bool charge = false;
  std::int16_t vx = 0;                 // mm/s forward
  std::int16_t vy = 0;                 // mm/s left
  std::int16_t omega = 0;              // mrad/s counter-clockwise
  std::uint8_t kick_speed = 0;         // kKickSpeedLsb m/s per LSB
  std::uint8_t dribbler = 0;           // 0..kDribblerMax
  std::uint8_t flags = 0;              // kFlag*
};

// One 32-byte air packet.
struct CommandFrame {
  std::uint8_t seq = 0;
  bool yellow = false;
  std::uint8_t index = 0;              // packet index within the cycle, 0..7
  bool last = true;                    // last packet of the cycle
  std::uint8_t count = 0;              // valid entries in robots[], 0..3
  Command robots[kRobotsPerPacket];
};

// One robot's feedback, in air units.
struct Feedback {
  std::uint8_t id = 0;
  bool yellow = false;
  bool ball_in_barrier = false;
  bool kicker_ready = false;
  bool ball_contact = false;
  std::uint8_t last_seq = 0;
  std::uint8_t battery = 0;            // kBatteryLsb V per LSB
  std::uint8_t capacitor = 0;          // kCapacitorLsb V per LSB
  std::uint16_t errors = 0;            // kErr*
  std::int16_t wheel[4] = {0, 0, 0, 0};  // kWheelSpeedLsb rad/s; FR, BR, BL, FL
  std::uint8_t rx_count = 0;
};

enum class Status : std::uint8_t {
  Ok = 0,
  BadLength,   // not exactly kCommandFrameSize / kFeedbackFrameSize bytes
  BadVersion,  // byte 0 is not kVersion
  BadCrc,
  BadField,    // CRC fine but a field is out of range (count > 3, trigger 3, reserved bit set, ...)
};
const char* status_name(Status s);

// CRC-16/CCITT-FALSE; check value crc16("123456789") = 0x29B1.
std::uint16_t crc16(const std::uint8_t* data, std::size_t n, std::uint16_t crc = 0xFFFF);

// SI -> air units, rounding to nearest and saturating; NaN maps to 0.
std::int16_t velocity_to_air(float m_per_s);
std::int16_t angular_to_air(float rad_per_s);
std::uint8_t kick_speed_to_air(float m_per_s);   // clamped to 0..12.75 m/s
std::uint8_t dribbler_to_air(float fraction);    // fraction of full speed, clamped to 0..1
std::uint8_t battery_to_air(float volts);
std::uint8_t capacitor_to_air(float volts);
std::int16_t wheel_speed_to_air(float rad_per_s);
// Air units -> SI.
inline float velocity_from_air(std::int16_t v) { return static_cast<float>(v) / kVelocityScale; }
inline float angular_from_air(std::int16_t v) { return static_cast<float>(v) / kAngularScale; }
inline float kick_speed_from_air(std::uint8_t v) { return static_cast<float>(v) * kKickSpeedLsb; }
inline float dribbler_from_air(std::uint8_t v) { return static_cast<float>(v) / kDribblerMax; }
inline float battery_from_air(std::uint8_t v) { return static_cast<float>(v) * kBatteryLsb; }
inline float capacitor_from_air(std::uint8_t v) { return static_cast<float>(v) * kCapacitorLsb; }
inline float wheel_speed_from_air(std::int16_t v) { return static_cast<float>(v) * kWheelSpeedLsb; }

// Writes exactly kCommandFrameSize bytes to out. Returns kCommandFrameSize, or 0 (out untouched)
// when the frame cannot be encoded: count > 3, index > 7, an id > 15 or an invalid trigger.
// Out-of-range flag and dribbler bits are masked.
std::size_t encode_command(const CommandFrame& frame, std::uint8_t* out);
// Decodes and validates one command packet. On any status but Ok, `frame` is unspecified.
Status decode_command(const std::uint8_t* data, std::size_t n, CommandFrame& frame);

// Writes exactly kFeedbackFrameSize bytes; returns kFeedbackFrameSize, or 0 if id > 15.
std::size_t encode_feedback(const Feedback& fb, std::uint8_t* out);
Status decode_feedback(const std::uint8_t* data, std::size_t n, Feedback& fb);

// --- COBS (Consistent Overhead Byte Stuffing) for the serial link -------------------------
// Encoded size of n bytes, without the 0x00 delimiter.
constexpr std::size_t cobs_max_encoded(std::size_t n) { return n + n / 254 + 1; }
// Encodes n bytes into out (capacity cap) WITHOUT the delimiter. Returns the encoded length,
// or 0 if cap is too small. The output contains no 0x00 byte.
std::size_t cobs_encode(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t cap);
// Decodes one frame (without delimiter). Returns false on a malformed frame (a 0x00 byte,
// a code running past the end, or output longer than cap); `out_n` gets the decoded length.
bool cobs_decode(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t cap,
                 std::size_t& out_n);
// The bytes to write to the serial link for one packet: 0x00, COBS(packet), 0x00. The leading
// delimiter ends any garbage the line picked up since the last frame, so noise between frames
// never costs the next frame; back-to-back delimiters are empty frames and ignored.
// Returns the total length, or 0 if cap is too small (cap >= cobs_max_encoded(n) + 2 suffices).
constexpr std::size_t kSerialFrameMax = cobs_max_encoded(kCommandFrameSize) + 2;  // 35 bytes
std::size_t serial_frame(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t cap);

// Incremental receiver for the serial byte stream: feed bytes as they arrive; a complete,
// well-formed frame is reported when its 0x00 delimiter arrives. Garbage (a frame too long
// for the buffer, or not valid COBS) is dropped up to the next 0x00, so the stream resyncs on
// the next frame. Empty frames (0x00 0x00) are ignored silently.
class CobsReceiver {
 public:
  static constexpr std::size_t kMaxFrame = 64;  // largest decoded frame accepted
  enum class Event : std::uint8_t { None, Frame, Error };

  // Feeds one byte. On Event::Frame, data()/size() hold the decoded frame until the next push.
  Event push(std::uint8_t byte);
  const std::uint8_t* data() const { return decoded_; }
  std::size_t size() const { return decoded_n_; }
  // Counters, for link statistics.
  std::uint32_t frames() const { return frames_; }
  std::uint32_t errors() const { return errors_; }
  void reset() { raw_n_ = 0; overflow_ = false; }

 private:
  std::uint8_t raw_[cobs_max_encoded(kMaxFrame)] = {};
  std::uint8_t decoded_[kMaxFrame] = {};
  std::size_t raw_n_ = 0;
  std::size_t decoded_n_ = 0;
  bool overflow_ = false;
  std::uint32_t frames_ = 0;
  std::uint32_t errors_ = 0;
};

}  // namespace sslkit::radio
