// Radio frame codec; freestanding (see codec.hpp): no heap, no exceptions, no libm.
#include "radio/codec.hpp"

#include <cstring>

namespace sslkit::radio {
namespace {

// 256-entry table for CRC-16/CCITT-FALSE, built at compile time (512 bytes of flash).
struct CrcTable {
  std::uint16_t v[256];
  constexpr CrcTable() : v() {
    for (unsigned i = 0; i < 256; ++i) {
      std::uint16_t c = static_cast<std::uint16_t>(i << 8);
      for (int b = 0; b < 8; ++b)
        c = static_cast<std::uint16_t>((c & 0x8000u) ? ((c << 1) ^ 0x1021u) : (c << 1));
      v[i] = c;
    }
  }
};
constexpr CrcTable kCrcTable;

// Round to nearest and saturate to [lo, hi]; NaN -> 0. Done in float without libm.
long to_fixed(float x, float scale, long lo, long hi) {
  if (!(x == x)) return 0;  // NaN
  const float y = x * scale;
  if (y >= static_cast<float>(hi)) return hi;
  if (y <= static_cast<float>(lo)) return lo;
  return static_cast<long>(y >= 0.0f ? y + 0.5f : y - 0.5f);
}

void put_le16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFF);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
std::uint16_t get_le16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
void put_be16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 8);
  p[1] = static_cast<std::uint8_t>(v & 0xFF);
}
std::uint16_t get_be16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}

bool record_ok(const Command& c) {
  return c.id <= kMaxRobotId && static_cast<std::uint8_t>(c.trigger) <= 2 &&
         static_cast<std::uint8_t>(c.kick_mode) <= 1;
}

}  // namespace

const char* status_name(Status s) {
  switch (s) {
    case Status::Ok: return "ok";
    case Status::BadLength: return "bad length";
    case Status::BadVersion: return "bad version";
    case Status::BadCrc: return "bad CRC";
    case Status::BadField: return "bad field";
  }
  return "unknown";
}

std::uint16_t crc16(const std::uint8_t* data, std::size_t n, std::uint16_t crc) {
  for (std::size_t i = 0; i < n; ++i)
    crc = static_cast<std::uint16_t>((crc << 8) ^ kCrcTable.v[((crc >> 8) ^ data[i]) & 0xFF]);
  return crc;
}

std::int16_t velocity_to_air(float v) {
  return static_cast<std::int16_t>(to_fixed(v, kVelocityScale, -32767, 32767));
}
std::int16_t angular_to_air(float w) {
  return static_cast<std::int16_t>(to_fixed(w, kAngularScale, -32767, 32767));
}
std::uint8_t kick_speed_to_air(float v) {
  return static_cast<std::uint8_t>(to_fixed(v, 1.0f / kKickSpeedLsb, 0, 255));
}
std::uint8_t dribbler_to_air(float f) {
  return static_cast<std::uint8_t>(to_fixed(f, static_cast<float>(kDribblerMax), 0, kDribblerMax));
}
std::uint8_t battery_to_air(float v) {
  return static_cast<std::uint8_t>(to_fixed(v, 1.0f / kBatteryLsb, 0, 255));
}
std::uint8_t capacitor_to_air(float v) {
  return static_cast<std::uint8_t>(to_fixed(v, 1.0f / kCapacitorLsb, 0, 255));
}
std::int16_t wheel_speed_to_air(float w) {
  return static_cast<std::int16_t>(to_fixed(w, 1.0f / kWheelSpeedLsb, -32767, 32767));
}

std::size_t encode_command(const CommandFrame& f, std::uint8_t* out) {
  if (f.count > kRobotsPerPacket || f.index >= kMaxPacketsPerCycle) return 0;
  for (std::size_t i = 0; i < f.count; ++i)
    if (!record_ok(f.robots[i])) return 0;
  std::uint8_t buf[kCommandFrameSize] = {};
  buf[0] = kVersion;
  buf[1] = f.seq;
  buf[2] = static_cast<std::uint8_t>(f.count | (f.index << 2) | (f.last ? 0x20 : 0) |
                                     (f.yellow ? 0x80 : 0));
  for (std::size_t i = 0; i < f.count; ++i) {
    const Command& c = f.robots[i];
    std::uint8_t* r = buf + 3 + i * kRecordSize;
    r[0] = static_cast<std::uint8_t>(c.id | (static_cast<std::uint8_t>(c.kick_mode) << 4) |
                                     (static_cast<std::uint8_t>(c.trigger) << 5) |
                                     (c.charge ? 0x80 : 0));
    put_le16(r + 1, static_cast<std::uint16_t>(c.vx));
    put_le16(r + 3, static_cast<std::uint16_t>(c.vy));
    put_le16(r + 5, static_cast<std::uint16_t>(c.omega));
    r[7] = c.kick_speed;
    const std::uint8_t drib = c.dribbler > kDribblerMax ? kDribblerMax : c.dribbler;
    r[8] = static_cast<std::uint8_t>(drib | ((c.flags & kFlagsMask) << 5));
  }
  put_be16(buf + 30, crc16(buf, 30));
  std::memcpy(out, buf, kCommandFrameSize);
  return kCommandFrameSize;
}

Status decode_command(const std::uint8_t* d, std::size_t n, CommandFrame& f) {
  if (n != kCommandFrameSize) return Status::BadLength;
  // The CRC first: a corrupted version byte is a transmission error, not a version mismatch.
  if (crc16(d, 30) != get_be16(d + 30)) return Status::BadCrc;
  if (d[0] != kVersion) return Status::BadVersion;
  const std::uint8_t h = d[2];
  if (h & 0x40) return Status::BadField;
  f.seq = d[1];
  f.count = h & 0x03;
  f.index = (h >> 2) & 0x07;
  f.last = (h & 0x20) != 0;
  f.yellow = (h & 0x80) != 0;
  if (f.count > kRobotsPerPacket) return Status::BadField;
  for (std::size_t i = 0; i < kRobotsPerPacket; ++i) {
    const std::uint8_t* r = d + 3 + i * kRecordSize;
    if (i >= f.count) {
      for (std::size_t k = 0; k < kRecordSize; ++k)
        if (r[k] != 0) return Status::BadField;
      f.robots[i] = Command{};
      continue;
    }
    Command& c = f.robots[i];
    c.id = r[0] & 0x0F;
    c.kick_mode = (r[0] & 0x10) ? KickMode::Chip : KickMode::Flat;
    const std::uint8_t trig = (r[0] >> 5) & 0x03;
    if (trig > 2) return Status::BadField;
    c.trigger = static_cast<Trigger>(trig);
    c.charge = (r[0] & 0x80) != 0;
    c.vx = static_cast<std::int16_t>(get_le16(r + 1));
    c.vy = static_cast<std::int16_t>(get_le16(r + 3));
    c.omega = static_cast<std::int16_t>(get_le16(r + 5));
    c.kick_speed = r[7];
    c.dribbler = r[8] & 0x1F;
    c.flags = static_cast<std::uint8_t>(r[8] >> 5);
    for (std::size_t j = 0; j < i; ++j)
      if (f.robots[j].id == c.id) return Status::BadField;  // one record per robot per packet
  }
  return Status::Ok;
}

std::size_t encode_feedback(const Feedback& fb, std::uint8_t* out) {
  if (fb.id > kMaxRobotId) return 0;
  std::uint8_t buf[kFeedbackFrameSize] = {};
  buf[0] = kVersion;
  buf[1] = static_cast<std::uint8_t>(fb.id | (fb.yellow ? 0x10 : 0) | (fb.ball_in_barrier ? 0x20 : 0) |
                                     (fb.kicker_ready ? 0x40 : 0) | (fb.ball_contact ? 0x80 : 0));
  buf[2] = fb.last_seq;
  buf[3] = fb.battery;
  buf[4] = fb.capacitor;
  put_le16(buf + 5, fb.errors);
  for (int i = 0; i < 4; ++i) put_le16(buf + 7 + 2 * i, static_cast<std::uint16_t>(fb.wheel[i]));
  buf[15] = fb.rx_count;
  put_be16(buf + 16, crc16(buf, 16));
  std::memcpy(out, buf, kFeedbackFrameSize);
  return kFeedbackFrameSize;
}

Status decode_feedback(const std::uint8_t* d, std::size_t n, Feedback& fb) {
  if (n != kFeedbackFrameSize) return Status::BadLength;
  if (crc16(d, 16) != get_be16(d + 16)) return Status::BadCrc;
  if (d[0] != kVersion) return Status::BadVersion;
  fb.id = d[1] & 0x0F;
  fb.yellow = (d[1] & 0x10) != 0;
  fb.ball_in_barrier = (d[1] & 0x20) != 0;
  fb.kicker_ready = (d[1] & 0x40) != 0;
  fb.ball_contact = (d[1] & 0x80) != 0;
  fb.last_seq = d[2];
  fb.battery = d[3];
  fb.capacitor = d[4];
  fb.errors = get_le16(d + 5);
  for (int i = 0; i < 4; ++i) fb.wheel[i] = static_cast<std::int16_t>(get_le16(d + 7 + 2 * i));
  fb.rx_count = d[15];
  return Status::Ok;
}

std::size_t cobs_encode(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t cap) {
  if (cap < cobs_max_encoded(n)) return 0;
  std::size_t code_pos = 0;  // where the current block's code byte goes
  std::size_t o = 1;
  std::uint8_t code = 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i] == 0) {
      out[code_pos] = code;
      code_pos = o++;
      code = 1;
      continue;
    }
    out[o++] = in[i];
    if (++code == 0xFF) {  // a full block of 254 non-zero bytes, no implied zero after it
      out[code_pos] = code;
      code_pos = o++;
      code = 1;
    }
  }
  out[code_pos] = code;
  return o;
}

bool cobs_decode(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t cap,
                 std::size_t& out_n) {
  std::size_t i = 0, o = 0;
  out_n = 0;
  while (i < n) {
    const std::uint8_t code = in[i++];
    if (code == 0) return false;
    const std::size_t run = static_cast<std::size_t>(code) - 1;
    if (run > n - i) return false;  // block runs past the end
    if (o + run > cap) return false;
    for (std::size_t k = 0; k < run; ++k) {
      if (in[i] == 0) return false;
      out[o++] = in[i++];
    }
    // A zero follows every block except a full one and the last one.
    if (code != 0xFF && i < n) {
      if (o >= cap) return false;
      out[o++] = 0;
    }
  }
  out_n = o;
  return true;
}

std::size_t serial_frame(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t cap) {
  if (cap < 2) return 0;
  const std::size_t k = cobs_encode(in, n, out + 1, cap - 2);
  if (k == 0) return 0;
  out[0] = 0;
  out[k + 1] = 0;
  return k + 2;
}

CobsReceiver::Event CobsReceiver::push(std::uint8_t byte) {
  if (byte != 0) {
    if (raw_n_ < sizeof raw_)
      raw_[raw_n_++] = byte;
    else
      overflow_ = true;
    return Event::None;
  }
  // Delimiter: end of a frame.
  const std::size_t n = raw_n_;
  const bool overflow = overflow_;
  raw_n_ = 0;
  overflow_ = false;
  if (n == 0 && !overflow) return Event::None;
  std::size_t m = 0;
  if (overflow || !cobs_decode(raw_, n, decoded_, kMaxFrame, m)) {
    decoded_n_ = 0;
    ++errors_;
    return Event::Error;
  }
  decoded_n_ = m;
  ++frames_;
  return Event::Frame;
}

}  // namespace sslkit::radio
