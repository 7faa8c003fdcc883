// Radio codec: layout, round trips, saturation, CRC, every single-bit error, COBS and fuzzing.
#include "radio/codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "core/rng.hpp"

namespace sslkit::radio {
namespace {

CommandFrame sample_frame() {
  CommandFrame f;
  f.seq = 0xA7;
  f.yellow = true;
  f.index = 2;
  f.last = true;
  f.count = 3;
  f.robots[0] = {3, KickMode::Chip, Trigger::OnBarrier, true, 1234, -567, 3141, 80, 31, kFlagFeedback};
  f.robots[1] = {15, KickMode::Flat, Trigger::Now, false, -32767, 32767, -1, 255, 0, kFlagStop};
  f.robots[2] = {0, KickMode::Flat, Trigger::Off, true, 0, 1, -2, 1, 16, kFlagTimeout | kFlagFeedback};
  return f;
}

Feedback sample_feedback() {
  Feedback fb;
  fb.id = 11;
  fb.yellow = true;
  fb.ball_in_barrier = true;
  fb.kicker_ready = false;
  fb.ball_contact = true;
  fb.last_seq = 200;
  fb.battery = 162;
  fb.capacitor = 187;
  fb.errors = kErrKicker | kErrWatchdog;
  fb.wheel[0] = -926;
  fb.wheel[1] = -926;
  fb.wheel[2] = 1309;
  fb.wheel[3] = 32767;
  fb.rx_count = 77;
  return fb;
}

void expect_same(const Command& a, const Command& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.kick_mode, b.kick_mode);
  EXPECT_EQ(a.trigger, b.trigger);
  EXPECT_EQ(a.charge, b.charge);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.vy, b.vy);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.kick_speed, b.kick_speed);
  EXPECT_EQ(a.dribbler, b.dribbler);
  EXPECT_EQ(a.flags, b.flags);
}

TEST(RadioCodec, Crc16CheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc16(reinterpret_cast<const std::uint8_t*>(s), 9), 0x29B1);
}

TEST(RadioCodec, CommandLayoutIsBitExact) {
  CommandFrame f;
  f.seq = 0x42;
  f.yellow = false;
  f.index = 1;
  f.last = false;
  f.count = 1;
  f.robots[0] = {5, KickMode::Chip, Trigger::Now, true, 1000, -1000, 0x1234, 100, 31, kFlagFeedback};
  std::uint8_t b[kCommandFrameSize];
  ASSERT_EQ(encode_command(f, b), kCommandFrameSize);
  EXPECT_EQ(b[0], 1);
  EXPECT_EQ(b[1], 0x42);
  EXPECT_EQ(b[2], 0x01 | (1 << 2));
  EXPECT_EQ(b[3], 5 | 0x10 | (1 << 5) | 0x80);
  EXPECT_EQ(b[4], 0xE8);  // 1000 = 0x03E8, little-endian
  EXPECT_EQ(b[5], 0x03);
  EXPECT_EQ(b[6], 0x18);  // -1000 = 0xFC18
  EXPECT_EQ(b[7], 0xFC);
  EXPECT_EQ(b[8], 0x34);
  EXPECT_EQ(b[9], 0x12);
  EXPECT_EQ(b[10], 100);
  EXPECT_EQ(b[11], 31 | (kFlagFeedback << 5));
  for (int i = 12; i < 30; ++i) EXPECT_EQ(b[i], 0) << i;
  const std::uint16_t crc = crc16(b, 30);
  EXPECT_EQ(b[30], crc >> 8);
  EXPECT_EQ(b[31], crc & 0xFF);
}

TEST(RadioCodec, CommandRoundTrip) {
  const CommandFrame f = sample_frame();
  std::uint8_t b[kCommandFrameSize];
  ASSERT_EQ(encode_command(f, b), kCommandFrameSize);
  CommandFrame g;
  ASSERT_EQ(decode_command(b, sizeof b, g), Status::Ok);
  EXPECT_EQ(g.seq, f.seq);
  EXPECT_EQ(g.yellow, f.yellow);
  EXPECT_EQ(g.index, f.index);
  EXPECT_EQ(g.last, f.last);
  ASSERT_EQ(g.count, 3);
  for (int i = 0; i < 3; ++i) expect_same(g.robots[i], f.robots[i]);
}

TEST(RadioCodec, FeedbackRoundTrip) {
  const Feedback fb = sample_feedback();
  std::uint8_t b[kFeedbackFrameSize];
  ASSERT_EQ(encode_feedback(fb, b), kFeedbackFrameSize);
  Feedback g;
  ASSERT_EQ(decode_feedback(b, sizeof b, g), Status::Ok);
  EXPECT_EQ(g.id, 11);
  EXPECT_TRUE(g.yellow);
  EXPECT_TRUE(g.ball_in_barrier);
  EXPECT_FALSE(g.kicker_ready);
  EXPECT_TRUE(g.ball_contact);
  EXPECT_EQ(g.last_seq, 200);
  EXPECT_EQ(g.battery, 162);
  EXPECT_EQ(g.capacitor, 187);
  EXPECT_EQ(g.errors, kErrKicker | kErrWatchdog);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(g.wheel[i], fb.wheel[i]);
  EXPECT_EQ(g.rx_count, 77);
  EXPECT_NEAR(battery_from_air(g.battery), 16.2f, 1e-4);
  EXPECT_NEAR(wheel_speed_from_air(g.wheel[2]), 13.09f, 1e-4);
}

TEST(RadioCodec, ScalingRoundsAndSaturates) {
  EXPECT_EQ(velocity_to_air(1.2344f), 1234);
  EXPECT_EQ(velocity_to_air(-1.2346f), -1235);
  EXPECT_EQ(velocity_to_air(100.0f), 32767);
  EXPECT_EQ(velocity_to_air(-100.0f), -32767);
  EXPECT_EQ(velocity_to_air(std::numeric_limits<float>::infinity()), 32767);
  EXPECT_EQ(velocity_to_air(-std::numeric_limits<float>::infinity()), -32767);
  EXPECT_EQ(velocity_to_air(std::nanf("")), 0);
  EXPECT_EQ(angular_to_air(3.14159f), 3142);
  EXPECT_EQ(angular_to_air(1e9f), 32767);
  EXPECT_EQ(kick_speed_to_air(6.5f), 130);
  EXPECT_EQ(kick_speed_to_air(-1.0f), 0);
  EXPECT_EQ(kick_speed_to_air(50.0f), 255);
  EXPECT_EQ(kick_speed_to_air(std::nanf("")), 0);
  EXPECT_EQ(dribbler_to_air(1.0f), kDribblerMax);
  EXPECT_EQ(dribbler_to_air(2.0f), kDribblerMax);
  EXPECT_EQ(dribbler_to_air(-0.5f), 0);
  EXPECT_EQ(dribbler_to_air(0.5f), 16);
  EXPECT_EQ(battery_to_air(16.8f), 168);
  EXPECT_EQ(battery_to_air(99.0f), 255);
  EXPECT_EQ(capacitor_to_air(-3.0f), 0);
  EXPECT_EQ(wheel_speed_to_air(-9.26f), -926);
  EXPECT_EQ(wheel_speed_to_air(-1e6f), -32767);
  EXPECT_FLOAT_EQ(velocity_from_air(velocity_to_air(-2.5f)), -2.5f);
  EXPECT_FLOAT_EQ(kick_speed_from_air(kick_speed_to_air(4.0f)), 4.0f);
}

TEST(RadioCodec, EncodeRejectsInvalidFramesAndMasksBits) {
  std::uint8_t b[kCommandFrameSize];
  std::memset(b, 0xEE, sizeof b);
  CommandFrame f = sample_frame();
  f.count = 4;
  EXPECT_EQ(encode_command(f, b), 0u);
  f = sample_frame();
  f.index = 8;
  EXPECT_EQ(encode_command(f, b), 0u);
  f = sample_frame();
  f.robots[1].id = 16;
  EXPECT_EQ(encode_command(f, b), 0u);
  f = sample_frame();
  f.robots[2].trigger = static_cast<Trigger>(3);
  EXPECT_EQ(encode_command(f, b), 0u);
  EXPECT_EQ(b[0], 0xEE);  // untouched on failure
  f = sample_frame();
  f.robots[0].dribbler = 200;   // saturates to full speed
  f.robots[0].flags = 0xFF;     // only defined flags survive
  ASSERT_EQ(encode_command(f, b), kCommandFrameSize);
  CommandFrame g;
  ASSERT_EQ(decode_command(b, sizeof b, g), Status::Ok);
  EXPECT_EQ(g.robots[0].dribbler, kDribblerMax);
  EXPECT_EQ(g.robots[0].flags, kFlagsMask);
  Feedback fb;
  fb.id = 16;
  EXPECT_EQ(encode_feedback(fb, b), 0u);
}

TEST(RadioCodec, DecodeRejectsBadLengthVersionAndFields) {
  std::uint8_t b[kCommandFrameSize];
  ASSERT_EQ(encode_command(sample_frame(), b), kCommandFrameSize);
  CommandFrame g;
  EXPECT_EQ(decode_command(b, 31, g), Status::BadLength);
  EXPECT_EQ(decode_command(b, 0, g), Status::BadLength);
  auto reseal = [](std::uint8_t* p) {
    const std::uint16_t c = crc16(p, 30);
    p[30] = static_cast<std::uint8_t>(c >> 8);
    p[31] = static_cast<std::uint8_t>(c);
  };
  std::uint8_t c[kCommandFrameSize];
  std::memcpy(c, b, sizeof c);
  c[0] = 2;
  reseal(c);
  EXPECT_EQ(decode_command(c, sizeof c, g), Status::BadVersion);
  std::memcpy(c, b, sizeof c);
  c[2] |= 0x40;  // reserved bit
  reseal(c);
  EXPECT_EQ(decode_command(c, sizeof c, g), Status::BadField);
  std::memcpy(c, b, sizeof c);
  c[3] |= 0x60;  // trigger 3
  reseal(c);
  EXPECT_EQ(decode_command(c, sizeof c, g), Status::BadField);
  std::memcpy(c, b, sizeof c);
  c[12] = c[3];  // duplicate robot id in record 1
  reseal(c);
  EXPECT_EQ(decode_command(c, sizeof c, g), Status::BadField);
  // count 1 with bytes left in an unused record
  CommandFrame one = sample_frame();
  one.count = 1;
  ASSERT_EQ(encode_command(one, c), kCommandFrameSize);
  ASSERT_EQ(decode_command(c, sizeof c, g), Status::Ok);
  c[20] = 1;
  reseal(c);
  EXPECT_EQ(decode_command(c, sizeof c, g), Status::BadField);

  std::uint8_t f[kFeedbackFrameSize];
  ASSERT_EQ(encode_feedback(sample_feedback(), f), kFeedbackFrameSize);
  Feedback fb;
  EXPECT_EQ(decode_feedback(f, 17, fb), Status::BadLength);
  EXPECT_EQ(decode_feedback(b, sizeof b, fb), Status::BadLength);
  EXPECT_EQ(decode_command(f, sizeof f, g), Status::BadLength);
}

// Exhaustive: every single-bit error anywhere in a frame (CRC bytes included) is rejected.
TEST(RadioCodec, EverySingleBitErrorInCommandIsRejected) {
  std::uint8_t b[kCommandFrameSize];
  ASSERT_EQ(encode_command(sample_frame(), b), kCommandFrameSize);
  int rejected = 0;
  for (std::size_t bit = 0; bit < kCommandFrameSize * 8; ++bit) {
    std::uint8_t c[kCommandFrameSize];
    std::memcpy(c, b, sizeof c);
    c[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    CommandFrame g;
    const Status s = decode_command(c, sizeof c, g);
    EXPECT_EQ(s, Status::BadCrc) << "bit " << bit;
    rejected += s != Status::Ok;
  }
  EXPECT_EQ(rejected, 256);
}

TEST(RadioCodec, EverySingleBitErrorInFeedbackIsRejected) {
  std::uint8_t b[kFeedbackFrameSize];
  ASSERT_EQ(encode_feedback(sample_feedback(), b), kFeedbackFrameSize);
  for (std::size_t bit = 0; bit < kFeedbackFrameSize * 8; ++bit) {
    std::uint8_t c[kFeedbackFrameSize];
    std::memcpy(c, b, sizeof c);
    c[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    Feedback g;
    EXPECT_EQ(decode_feedback(c, sizeof c, g), Status::BadCrc) << "bit " << bit;
  }
}

// Every 2-bit error too (HD 4 of CRC-16/CCITT for this length): 32640 pairs.
TEST(RadioCodec, EveryDoubleBitErrorInCommandIsRejected) {
  std::uint8_t b[kCommandFrameSize];
  ASSERT_EQ(encode_command(sample_frame(), b), kCommandFrameSize);
  int accepted = 0;
  for (std::size_t i = 0; i < 256; ++i)
    for (std::size_t j = i + 1; j < 256; ++j) {
      std::uint8_t c[kCommandFrameSize];
      std::memcpy(c, b, sizeof c);
      c[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
      c[j / 8] ^= static_cast<std::uint8_t>(1u << (j % 8));
      CommandFrame g;
      accepted += decode_command(c, sizeof c, g) == Status::Ok;
    }
  EXPECT_EQ(accepted, 0);
}

std::vector<std::uint8_t> cobs(const std::vector<std::uint8_t>& in) {
  std::vector<std::uint8_t> out(cobs_max_encoded(in.size()));
  const std::size_t n = cobs_encode(in.data(), in.size(), out.data(), out.size());
  out.resize(n);
  return out;
}

TEST(RadioCobs, KnownVectors) {
  using V = std::vector<std::uint8_t>;
  EXPECT_EQ(cobs(V{}), (V{0x01}));
  EXPECT_EQ(cobs(V{0x00}), (V{0x01, 0x01}));
  EXPECT_EQ(cobs(V{0x00, 0x00}), (V{0x01, 0x01, 0x01}));
  EXPECT_EQ(cobs(V{0x11, 0x22, 0x00, 0x33}), (V{0x03, 0x11, 0x22, 0x02, 0x33}));
  EXPECT_EQ(cobs(V{0x11, 0x00, 0x00, 0x00}), (V{0x02, 0x11, 0x01, 0x01, 0x01}));
  V run(254);
  for (int i = 0; i < 254; ++i) run[i] = static_cast<std::uint8_t>(i + 1);
  V enc = cobs(run);
  ASSERT_EQ(enc.size(), 256u);
  EXPECT_EQ(enc[0], 0xFF);
  EXPECT_EQ(enc[255], 0x01);
  V run255(255);
  for (int i = 0; i < 255; ++i) run255[i] = static_cast<std::uint8_t>(i % 255 + 1);
  enc = cobs(run255);
  ASSERT_EQ(enc.size(), 257u);
  EXPECT_EQ(enc[0], 0xFF);
  EXPECT_EQ(enc[255], 0x02);
}

TEST(RadioCobs, RoundTripRandomAndNoZeros) {
  Rng rng(7);
  for (int t = 0; t < 2000; ++t) {
    std::vector<std::uint8_t> in(rng.below(600));
    for (auto& x : in) x = rng.chance(0.3) ? 0 : static_cast<std::uint8_t>(rng.below(256));
    const auto enc = cobs(in);
    ASSERT_FALSE(enc.empty());
    ASSERT_LE(enc.size(), cobs_max_encoded(in.size()));
    for (auto x : enc) ASSERT_NE(x, 0);
    std::vector<std::uint8_t> dec(in.size() + 1);
    std::size_t n = 0;
    ASSERT_TRUE(cobs_decode(enc.data(), enc.size(), dec.data(), dec.size(), n));
    dec.resize(n);
    ASSERT_EQ(dec, in);
  }
}

TEST(RadioCobs, EncodeAndDecodeRespectCapacity) {
  const std::uint8_t in[4] = {1, 2, 0, 3};
  std::uint8_t out[8];
  EXPECT_EQ(cobs_encode(in, 4, out, 4), 0u);
  EXPECT_EQ(cobs_encode(in, 4, out, 5), 5u);
  std::uint8_t dec[4];
  std::size_t n = 99;
  EXPECT_FALSE(cobs_decode(out, 5, dec, 3, n));
  EXPECT_TRUE(cobs_decode(out, 5, dec, 4, n));
  EXPECT_EQ(n, 4u);
  const std::uint8_t bad_zero[3] = {0x03, 0x00, 0x01};
  EXPECT_FALSE(cobs_decode(bad_zero, 3, dec, 4, n));
  const std::uint8_t past_end[2] = {0x05, 0x01};
  EXPECT_FALSE(cobs_decode(past_end, 2, dec, 4, n));
  std::uint8_t framed[8];
  EXPECT_EQ(serial_frame(in, 4, framed, 6), 0u);
  ASSERT_EQ(serial_frame(in, 4, framed, 7), 7u);
  EXPECT_EQ(framed[0], 0);  // leading delimiter: ends any garbage before the frame
  EXPECT_EQ(framed[6], 0);
  EXPECT_EQ(kSerialFrameMax, 35u);
}

std::vector<std::uint8_t> framed_command(std::uint8_t seq) {
  CommandFrame f = sample_frame();
  f.seq = seq;
  std::uint8_t b[kCommandFrameSize];
  EXPECT_EQ(encode_command(f, b), kCommandFrameSize);
  std::vector<std::uint8_t> out(kSerialFrameMax);
  out.resize(serial_frame(b, sizeof b, out.data(), out.size()));
  return out;
}

// Garbage between frames (including garbage longer than the buffer) costs no valid frame.
TEST(RadioCobs, ReceiverResyncsAfterGarbage) {
  std::vector<std::uint8_t> stream;
  auto add = [&](const std::vector<std::uint8_t>& v) { stream.insert(stream.end(), v.begin(), v.end()); };
  add({0x13, 0x37, 0xFF});           // garbage before the first delimiter
  add(framed_command(1));
  add({0x00, 0x00});                 // empty frames: ignored
  add({0x07, 0x01, 0x02, 0x00});     // invalid COBS (code past end)
  add(framed_command(2));
  add(std::vector<std::uint8_t>(500, 0x5A));  // overlong garbage run
  add({0x00});
  add(framed_command(3));
  add({0x02, 0x09, 0x00});           // valid COBS but not a radio frame
  add(framed_command(4));

  CobsReceiver rx;
  std::vector<int> seqs;
  int other = 0;
  for (std::uint8_t byte : stream) {
    if (rx.push(byte) != CobsReceiver::Event::Frame) continue;
    CommandFrame f;
    if (decode_command(rx.data(), rx.size(), f) == Status::Ok)
      seqs.push_back(f.seq);
    else
      ++other;
  }
  EXPECT_EQ(seqs, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(rx.errors(), 3u);  // the garbage prefix (code past end), the bad frame, the overflow
  EXPECT_EQ(other, 1);          // the 1-byte frame is valid COBS but no radio frame
}

// Property: whatever garbage (zeros included) lies between frames, every frame sent with
// serial_frame() is received intact, because each one starts with its own delimiter.
TEST(RadioCobs, RandomGarbageBetweenFramesNeverCostsAFrame) {
  Rng rng(99);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::uint8_t> stream;
    const int frames = 1 + static_cast<int>(rng.below(20));
    for (int k = 0; k < frames; ++k) {
      const std::size_t g = rng.below(80);
      for (std::size_t i = 0; i < g; ++i)
        stream.push_back(rng.chance(0.2) ? 0 : static_cast<std::uint8_t>(rng.below(256)));
      const auto f = framed_command(static_cast<std::uint8_t>(k));
      stream.insert(stream.end(), f.begin(), f.end());
    }
    CobsReceiver rx;
    std::vector<int> seqs;
    for (std::uint8_t byte : stream) {
      if (rx.push(byte) != CobsReceiver::Event::Frame) continue;
      CommandFrame f;
      if (decode_command(rx.data(), rx.size(), f) == Status::Ok) seqs.push_back(f.seq);
    }
    ASSERT_EQ(static_cast<int>(seqs.size()), frames) << "trial " << trial;
    for (int k = 0; k < frames; ++k) ASSERT_EQ(seqs[static_cast<std::size_t>(k)], k);
  }
}

// Seeded random mutation fuzzing of both decoders and the serial receiver: no crash, no
// out-of-bounds access (run under ASan/UBSan in the sanitizer build), and anything accepted
// re-encodes to the very same bytes (the decoder accepts only canonical frames).
TEST(RadioCodecFuzz, RandomMutationsNeverCrashAndAcceptedFramesAreCanonical) {
  Rng rng(20261213);
  std::uint8_t base_cmd[kCommandFrameSize];
  std::uint8_t base_fb[kFeedbackFrameSize];
  ASSERT_EQ(encode_command(sample_frame(), base_cmd), kCommandFrameSize);
  ASSERT_EQ(encode_feedback(sample_feedback(), base_fb), kFeedbackFrameSize);
  int accepted = 0;
  CobsReceiver rx;
  for (int iter = 0; iter < 200000; ++iter) {
    std::uint8_t buf[48];
    std::size_t n;
    const bool cmd = rng.chance(0.5);
    if (rng.chance(0.1)) {  // pure noise of random length
      n = rng.below(sizeof buf + 1);
      for (std::size_t i = 0; i < n; ++i) buf[i] = static_cast<std::uint8_t>(rng.below(256));
    } else {
      n = cmd ? kCommandFrameSize : kFeedbackFrameSize;
      std::memcpy(buf, cmd ? base_cmd : base_fb, n);
      const int flips = 1 + static_cast<int>(rng.below(6));
      for (int k = 0; k < flips; ++k) {
        switch (rng.below(4)) {
          case 0: buf[rng.below(n)] ^= static_cast<std::uint8_t>(1u << rng.below(8)); break;
          case 1: buf[rng.below(n)] = static_cast<std::uint8_t>(rng.below(256)); break;
          case 2: if (n > 0) --n; break;
          default: if (n < sizeof buf) buf[n++] = static_cast<std::uint8_t>(rng.below(256)); break;
        }
      }
      // Sometimes reseal the CRC, so the field checks behind it get exercised too.
      if (rng.chance(0.3) && n >= 2) {
        const std::uint16_t c = crc16(buf, n - 2);
        buf[n - 2] = static_cast<std::uint8_t>(c >> 8);
        buf[n - 1] = static_cast<std::uint8_t>(c);
      }
    }
    CommandFrame f;
    if (decode_command(buf, n, f) == Status::Ok) {
      std::uint8_t again[kCommandFrameSize];
      ASSERT_EQ(encode_command(f, again), kCommandFrameSize);
      ASSERT_EQ(std::memcmp(again, buf, n), 0) << "iteration " << iter;
      ++accepted;
    }
    Feedback fb;
    if (decode_feedback(buf, n, fb) == Status::Ok) {
      std::uint8_t again[kFeedbackFrameSize];
      ASSERT_EQ(encode_feedback(fb, again), kFeedbackFrameSize);
      ASSERT_EQ(std::memcmp(again, buf, n), 0) << "iteration " << iter;
      ++accepted;
    }
    std::uint8_t out[64];
    std::size_t m = 0;
    (void)cobs_decode(buf, n, out, sizeof out, m);
    ASSERT_LE(m, sizeof out);
    for (std::size_t i = 0; i < n; ++i) {
      if (rx.push(buf[i]) == CobsReceiver::Event::Frame) {
        ASSERT_LE(rx.size(), CobsReceiver::kMaxFrame);
      }
    }
  }
  EXPECT_GT(accepted, 0);  // resealed mutations of legal fields do get through
}

}  // namespace
}  // namespace sslkit::radio
