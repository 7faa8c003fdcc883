#pragma once
// Any input endpoint as a stream of envelopes, any output endpoint as a sink:
// one implementation for every tool.
//
//   auto vision  = sslkit::MessageSource::open(opt.in,      {.kind = sslkit::DatagramKind::kVision});
//   auto referee = sslkit::MessageSource::open(opt.referee, {.kind = sslkit::DatagramKind::kReferee});
//   std::vector<sslkit::MessageSource*> srcs{vision.get(), referee.get()};
//   sslkit::Envelope env;
//   for (;;) {
//     int i = sslkit::poll_sources(srcs, 100);
//     if (i == sslkit::kAllEnded) break;
//     if (i >= 0 && srcs[i]->next(env, 0) == sslkit::MessageSource::Status::kMessage) handle(env);
//   }
//
//   auto out = sslkit::MessageSink::open(opt.out, {.format = sslkit::parse_format(opt.format)});
//   out->write(env); out->commit();
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/endpoint.hpp"
#include "io/stream.hpp"
#include "sslkit.pb.h"

namespace sslkit {

// What a UDP datagram holds. Files and stdin need no kind: they are detected.
enum class DatagramKind {
  kEnvelope,       // a serialized sslkit.Envelope (our own tools talking over UDP)
  kVision,         // SSL_WrapperPacket (10006, grSim 10020)
  kVisionLegacy,   // RoboCup2014Legacy wrapper (10005)
  kReferee,        // Referee (10003)
  kTracked,        // TrackerWrapperPacket (10010)
  kGrsimStatus,    // grSim Robots_Status (30011 blue / 30012 yellow) -> feedback
  kSimFeedback,    // simulation protocol RobotControlResponse (10301 / 10302) -> feedback
};
// "envelope", "vision", "vision_legacy", "referee", "tracked", "grsim_status", "sim_feedback".
DatagramKind parse_datagram_kind(std::string_view name);
const char* datagram_kind_name(DatagramKind k);

// Decodes one datagram into env's payload (t_ns/source/seq are left to the caller,
// except for kEnvelope, which carries its own). false and *error on garbage; never
// throws on any input. `team` fills feedback.team for grSim status (the port
// tells the team; 0 = unknown).
bool decode_datagram(DatagramKind kind, std::string_view bytes, Envelope& env, std::string* error = nullptr,
                     int team = 0);
// The official datagram for an envelope's payload: vision -> SSL_WrapperPacket
// bytes, referee -> Referee, tracked -> TrackerWrapperPacket, vision_legacy ->
// legacy wrapper, raw -> its data; our own kinds -> the whole envelope.
std::string encode_datagram(const Envelope& env);

struct SourceOptions {
  DatagramKind kind = DatagramKind::kEnvelope;  // for udp:// inputs
  EnvelopeReaderOptions reader;                 // for files and stdin
  // Garbage datagrams: the first `report_first` are reported one by one, then
  // at most one summary every `report_every_s` seconds.
  int report_first = 5;
  double report_every_s = 10.0;
};

class MessageSource {
 public:
  enum class Status { kMessage, kTimeout, kEnd };
  // Files and "-" via EnvelopeReader (log, JSON, binary, gzip detected); udp://
  // decoded by opts.kind. serial:, grsim:// and simctl:// are not message inputs
  // (UsageError saying so). `option` names the command-line option for errors.
  static std::unique_ptr<MessageSource> open(const std::string& uri, SourceOptions opts = {},
                                             std::string_view option = {});
  virtual ~MessageSource() = default;
  // The next envelope, waiting at most timeout_ms (-1 forever, 0 no wait).
  virtual Status next(Envelope& env, int timeout_ms = -1) = 0;
  // The descriptor to poll, or -1 when there is none (a file: always ready).
  virtual int poll_fd() const = 0;
  // True when next() can return without waiting for the descriptor (buffered data, a file).
  virtual bool ready() const = 0;
  virtual bool ended() const = 0;
  // Bad input was seen (reported): a tool exits 1 at the end.
  virtual bool damaged() const = 0;
  virtual const std::string& name() const = 0;
  std::uint64_t count() const { return count_; }

 protected:
  std::uint64_t count_ = 0;
};

inline constexpr int kAllEnded = -2;
// Waits until one of the sources is ready (buffered data or readable descriptor)
// and returns its index; -1 on timeout (or a signal), kAllEnded when all ended.
// Ready sources are served round-robin so that a fast file cannot starve UDP.
int poll_sources(const std::vector<MessageSource*>& sources, int timeout_ms);

struct SinkOptions {
  // For "-" and stream files. Unset: by the file name (.jsonl[.gz] -> json,
  // .pb[.gz] -> pb), else json.
  std::optional<StreamFormat> format;
  GzipOutputOptions out;                      // atomic files, gzip by name, refuse_inputs
  std::optional<bool> flush_each;             // default: on unless a regular file
};

class MessageSink {
 public:
  // "-" and files: JSON or binary by opts.format, an SSL log when the name ends in
  // .log or .log.gz (envelopes without a log type are skipped with one warning per
  // kind); udp:// sends encode_datagram(env). serial:, grsim://, simctl:// need
  // the radio's encoding (lib/radio): UsageError here.
  static std::unique_ptr<MessageSink> open(const std::string& uri, SinkOptions opts = {}, std::string_view option = {});
  virtual ~MessageSink() = default;
  virtual void write(const Envelope& env) = 0;
  virtual void flush() = 0;
  // Required for files (atomic rename); harmless for the others.
  virtual void commit() = 0;
  virtual const std::string& name() const = 0;
  std::uint64_t count() const { return count_; }
  std::uint64_t skipped() const { return skipped_; }

 protected:
  std::uint64_t count_ = 0;
  std::uint64_t skipped_ = 0;
};

}  // namespace sslkit
