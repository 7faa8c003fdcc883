#include "targets.hpp"

#include "core/error.hpp"
#include "io/gzip.hpp"
#include "io/fixture.hpp"
#include "io/log_file.hpp"
#include "io/samples.hpp"
#include "io/source.hpp"
#include "io/stream.hpp"
#include "radio/codec.hpp"

#include <cstring>

namespace sslkit::fuzz {
namespace {

std::string as_string(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

std::string gzip(const std::string& s) {
  auto sink = std::make_unique<StringSink>();
  StringSink* raw = sink.get();
  GzipSink gz(std::move(sink), 1);
  gz.write(s);
  gz.commit();
  return raw->data();
}

// ---- SSL log reader ---------------------------------------------------------------

void log_reader(const std::uint8_t* data, std::size_t size) {
  // Two caps: the default, and a tiny one so the over-cap path is reached often.
  for (std::size_t cap : {kDefaultMaxRecord, std::size_t{64}}) {
    LogReaderOptions o;
    o.max_record = cap;
    o.deliver_index = cap == 64;
    std::size_t damage = 0;
    o.on_damage = [&](const LogDamage& d) {
      ++damage;
      if (d.end < d.begin) __builtin_trap();  // a damage range must be a range
    };
    try {
      LogReader r(std::make_unique<MemorySource>(as_string(data, size), "fuzz.log"), o);
      LogRecord rec;
      std::uint64_t last = 0;
      while (r.next(rec)) {
        if (rec.payload.size() > cap) __builtin_trap();        // the cap holds
        if (rec.offset < last) __builtin_trap();               // records move forward
        last = rec.offset;
      }
      if (r.damaged() != (damage > 0)) __builtin_trap();
    } catch (const DataError&) {
      // not a log (bad header): reported, fine
    }
  }
}

std::vector<std::string> log_seeds() {
  auto envs = test::sample_envelopes();
  std::string log = test::log_header();
  std::int64_t t = 1700000000000000000LL;
  std::vector<std::uint64_t> offsets;
  for (const auto& e : envs) {
    LogRecord rec;
    if (!envelope_to_log_record(e, rec)) continue;
    offsets.push_back(log.size());
    log += test::log_record(t += 16000000, rec.type, rec.payload);
  }
  std::string indexed = log;
  std::string idx = encode_index(offsets);
  indexed += test::log_record(0, 6, idx);
  return {log, indexed, gzip(log), log.substr(0, log.size() - 7), test::log_header() + std::string(40, '\x01'),
          gzip(log).substr(0, 60)};
}

// ---- envelope reader (log, JSON, binary, gzip) ----------------------------------------

void envelope_reader(const std::uint8_t* data, std::size_t size) {
  EnvelopeReaderOptions o;
  o.on_damage = [](const StreamDamage&) {};
  o.log.on_damage = [](const LogDamage&) {};
  o.max_message = 1 << 16;
  o.max_line = 1 << 16;
  try {
    EnvelopeReader r(std::make_unique<MemorySource>(as_string(data, size), "fuzz"), o);
    Envelope env;
    int n = 0;
    while (r.next(env)) {
      // Everything read must be writable again in both encodings.
      if (++n > 8) continue;  // JSON is the slow part: bound the per-input cost
      try {
        std::string json = envelope_to_json(env);
        Envelope back;
        std::string err;
        envelope_from_json(json, back, &err);
      } catch (const Error&) {
        // JSON printing can refuse (e.g. invalid UTF-8 in a string): an Error, not a crash
      }
      std::string bin;
      env.SerializePartialToString(&bin);
      LogRecord rec;
      envelope_to_log_record(env, rec);
    }
  } catch (const DataError&) {
  }
}

std::vector<std::string> envelope_seeds() {
  auto envs = test::sample_envelopes();
  std::string json, pb;
  for (const auto& e : envs) {
    json += envelope_to_json(e) + "\n";
    std::string b;
    e.SerializePartialToString(&b);
    std::string len;
    std::size_t n = b.size();
    do {
      len.push_back(static_cast<char>((n & 0x7f) | (n > 0x7f ? 0x80 : 0)));
      n >>= 7;
    } while (n);
    pb += len + b;
  }
  auto logs = log_seeds();
  return {json, pb, gzip(json), gzip(pb), logs[0], "{}\n{\"t_ns\":\"1\"}\n", std::string("\x00", 1)};
}

// ---- datagram decoders ----------------------------------------------------------------

template <DatagramKind K>
void datagram(const std::uint8_t* data, std::size_t size) {
  Envelope env;
  std::string err;
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (decode_datagram(K, bytes, env, &err, static_cast<int>(size % 3))) {
    std::string out = encode_datagram(env);
    (void)out;
  } else if (err.empty()) {
    __builtin_trap();  // a rejection must say why
  }
}

std::vector<std::string> payloads(Envelope::PayloadCase which) {
  std::vector<std::string> out;
  for (const auto& e : test::sample_envelopes())
    if (e.payload_case() == which) out.push_back(encode_datagram(e));
  return out;
}

template <DatagramKind K>
std::vector<std::string> datagram_seeds() {
  switch (K) {
    case DatagramKind::kEnvelope: {
      std::vector<std::string> out;
      for (const auto& e : test::sample_envelopes()) out.push_back(e.SerializePartialAsString());
      return out;
    }
    case DatagramKind::kVision: return payloads(Envelope::kVision);
    case DatagramKind::kVisionLegacy: return payloads(Envelope::kVisionLegacy);
    case DatagramKind::kReferee: return payloads(Envelope::kReferee);
    case DatagramKind::kTracked: return payloads(Envelope::kTracked);
    case DatagramKind::kGrsimStatus:
      // robots_status {robot_id 3, infrared 1, flat 0, chip 1}, twice
      return {test::unhex("0a 08 08 03 10 01 18 00 20 01 0a 08 08 00 10 00 18 00 20 00")};
    case DatagramKind::kSimFeedback:
      // errors {code "E1", message "bad"}, feedback {id 3, contact 1}
      return {test::unhex("0a 09 0a 02 45 31 12 03 62 61 64 12 04 08 03 10 01")};
  }
  return {};
}

// ---- radio link (serial byte stream from the base station / robots) -------------------

// Bytes off the serial line through the COBS receiver into both frame decoders: whatever
// decodes must re-encode to the very same bytes (the codec has no lossy fields on the air).
void radio_link(const std::uint8_t* data, std::size_t size) {
  radio::CobsReceiver rx;
  for (std::size_t i = 0; i < size; ++i) {
    if (rx.push(data[i]) != radio::CobsReceiver::Event::Frame) continue;
    std::uint8_t again[radio::kCommandFrameSize];
    radio::CommandFrame cmd;
    if (radio::decode_command(rx.data(), rx.size(), cmd) == radio::Status::Ok) {
      if (radio::encode_command(cmd, again) != radio::kCommandFrameSize ||
          std::memcmp(again, rx.data(), radio::kCommandFrameSize) != 0)
        __builtin_trap();
    }
    radio::Feedback fb;
    if (radio::decode_feedback(rx.data(), rx.size(), fb) == radio::Status::Ok) {
      if (radio::encode_feedback(fb, again) != radio::kFeedbackFrameSize ||
          std::memcmp(again, rx.data(), radio::kFeedbackFrameSize) != 0)
        __builtin_trap();
    }
  }
}

std::vector<std::string> radio_seeds() {
  radio::CommandFrame cmd;
  cmd.seq = 7;
  cmd.count = 2;
  cmd.robots[0].id = 3;
  cmd.robots[0].vx = 1200;
  cmd.robots[0].trigger = radio::Trigger::OnBarrier;
  cmd.robots[1].id = 9;
  cmd.robots[1].omega = -3000;
  std::uint8_t packet[radio::kCommandFrameSize];
  std::uint8_t line[radio::kSerialFrameMax];
  radio::encode_command(cmd, packet);
  std::size_t n = radio::serial_frame(packet, sizeof packet, line, sizeof line);
  std::string command(reinterpret_cast<const char*>(line), n);
  radio::Feedback fb;
  fb.id = 3;
  fb.battery = 160;
  fb.wheel[2] = -500;
  std::uint8_t fpacket[radio::kFeedbackFrameSize];
  radio::encode_feedback(fb, fpacket);
  n = radio::serial_frame(fpacket, sizeof fpacket, line, sizeof line);
  std::string feedback(reinterpret_cast<const char*>(line), n);
  return {command, feedback, command + "garbage" + feedback};
}

}  // namespace

const std::vector<TargetInfo>& targets() {
  static const std::vector<TargetInfo> all = {
      {"log_reader", log_reader, log_seeds},
      {"envelope_reader", envelope_reader, envelope_seeds},
      {"datagram_envelope", datagram<DatagramKind::kEnvelope>, datagram_seeds<DatagramKind::kEnvelope>},
      {"datagram_vision", datagram<DatagramKind::kVision>, datagram_seeds<DatagramKind::kVision>},
      {"datagram_vision_legacy", datagram<DatagramKind::kVisionLegacy>, datagram_seeds<DatagramKind::kVisionLegacy>},
      {"datagram_referee", datagram<DatagramKind::kReferee>, datagram_seeds<DatagramKind::kReferee>},
      {"datagram_tracked", datagram<DatagramKind::kTracked>, datagram_seeds<DatagramKind::kTracked>},
      {"datagram_grsim_status", datagram<DatagramKind::kGrsimStatus>, datagram_seeds<DatagramKind::kGrsimStatus>},
      {"datagram_sim_feedback", datagram<DatagramKind::kSimFeedback>, datagram_seeds<DatagramKind::kSimFeedback>},
      {"radio_link", radio_link, radio_seeds},
  };
  return all;
}

const TargetInfo* find_target(const std::string& name) {
  for (const auto& t : targets())
    if (name == t.name) return &t;
  return nullptr;
}

}  // namespace sslkit::fuzz
