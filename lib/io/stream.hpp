#pragma once
// The envelope stream between sslkit tools (docs/STREAM.md): sslkit.Envelope as
// JSON Lines or as length-delimited binary, and SSL log files read as envelopes.
//
//   sslkit::EnvelopeReader in("-");                 // log, .gz, JSON or binary: detected
//   sslkit::Envelope env;
//   while (in.next(env)) { if (env.has_vision()) ... }
//
//   sslkit::EnvelopeWriter out("-", sslkit::parse_format("json"));
//   out.write(env); out.commit();
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "io/bytes.hpp"
#include "io/gzip.hpp"
#include "io/log_file.hpp"
#include "sslkit.pb.h"

namespace sslkit {

enum class StreamFormat { kJson, kPb };
// "json" | "pb" (also "jsonl", "binary"); anything else is a UsageError.
StreamFormat parse_format(std::string_view name);
const char* format_name(StreamFormat f);

// What a reader found in the first bytes.
enum class StreamKind { kEmpty, kLog, kJson, kPb };
const char* kind_name(StreamKind k);
// Detection rule on the first bytes (after gzip is undone): "SSL_LOG_FILE" -> log;
// '{' followed by '"', '}' or whitespace -> JSON (the envelope never uses fields 4
// and 15, so binary cannot start like that); nothing -> empty; else binary.
StreamKind detect_kind(std::string_view head);

inline constexpr std::size_t kDefaultMaxMessage = 16u << 20;  // 16 MiB, as the log cap

// ---- single envelopes ------------------------------------------------------------

// The protobuf JSON mapping with the .proto field names, on one line.
std::string envelope_to_json(const Envelope& env);
// false (and *error set) when the text is not a valid Envelope in JSON.
bool envelope_from_json(std::string_view json, Envelope& env, std::string* error = nullptr);

// A log record as an envelope: type 4 -> vision, 3 -> referee, 5 -> tracked,
// 2 -> vision_legacy; any other type, or a payload that does not parse as its
// type (required fields included), -> raw {log_type, data}, kept verbatim.
// t_ns = the record's time, source as given (e.g. "log:match.log.gz").
void log_record_to_envelope(const LogRecord& rec, const std::string& source, Envelope& env);
// The reverse, for the payloads that have a log type. false (and *why) for the
// others: world state, plans, commands and feedback are not loggable.
bool envelope_to_log_record(const Envelope& env, LogRecord& rec, std::string* why = nullptr);
// The log type of an envelope's payload, or -1.
int log_type_of(const Envelope& env);
// Name of the set payload ("vision", "referee", ..., "none").
const char* payload_name(const Envelope& env);

// ---- writer ------------------------------------------------------------------------

struct EnvelopeWriterOptions {
  // Flush after every envelope, so a pipeline downstream sees each message at
  // once. Default for paths: on unless the output is a regular file.
  std::optional<bool> flush_each;
  GzipOutputOptions out;  // for the path constructor: atomic, gzip by name
};

class EnvelopeWriter {
 public:
  EnvelopeWriter(std::unique_ptr<ByteSink> sink, StreamFormat format, bool flush_each = false);
  // "-" = stdout.
  EnvelopeWriter(const std::string& path, StreamFormat format, EnvelopeWriterOptions opts = {});
  void write(const Envelope& env);
  void flush();
  void commit();
  StreamFormat format() const { return format_; }
  std::uint64_t written() const { return count_; }
  const std::string& name() const { return sink_->name(); }

 private:
  std::unique_ptr<ByteSink> sink_;
  StreamFormat format_;
  bool flush_each_;
  std::string scratch_;
  std::uint64_t count_ = 0;
};

// ---- reader ------------------------------------------------------------------------

struct StreamDamage {
  std::string file;
  std::uint64_t offset = 0;  // byte offset (uncompressed) of the bad line/message
  std::uint64_t line = 0;    // JSON line number (1-based), 0 for binary and logs
  std::uint64_t end = 0;     // end of the skipped bytes, if known (>= offset)
  std::string what;
  std::string where() const;  // "FILE: line N", "FILE: offset N" or "FILE: bytes N..M"
};

struct EnvelopeReaderOptions {
  std::size_t max_message = kDefaultMaxMessage;   // binary message cap [bytes]
  std::size_t max_line = 4 * kDefaultMaxMessage;  // JSON line cap [bytes] (base64 and names grow data)
  LogReaderOptions log;                           // for SSL log inputs (its on_damage is replaced)
  std::string source;  // envelope source for log inputs; default "log:NAME"
  // Called for every bad line/message; without it, sslkit::warn prints it.
  std::function<void(const StreamDamage&)> on_damage;
};

class EnvelopeReader {
 public:
  explicit EnvelopeReader(const std::string& path, EnvelopeReaderOptions opts = {});
  explicit EnvelopeReader(std::unique_ptr<ByteSource> src, EnvelopeReaderOptions opts = {});
  ~EnvelopeReader();
  EnvelopeReader(const EnvelopeReader&) = delete;
  EnvelopeReader& operator=(const EnvelopeReader&) = delete;

  // The next envelope; false at the end. Bad lines/messages are reported and skipped.
  bool next(Envelope& env);
  StreamKind kind() const { return kind_; }
  const std::string& name() const;
  bool damaged() const { return damage_count_ > 0; }
  std::size_t damage_count() const { return damage_count_; }
  std::uint64_t read_count() const { return count_; }
  // The fd to poll (stdin, a pipe), or -1.
  int poll_fd() const;
  // True when bytes are held inside the reader (or a gzip layer may hold some), so
  // next() can proceed without the descriptor becoming readable.
  bool buffered() const;

 private:
  void report(StreamDamage d);
  bool next_json(Envelope& env);
  bool next_pb(Envelope& env);
  std::size_t fill(std::size_t want);

  EnvelopeReaderOptions opts_;
  std::unique_ptr<PeekSource> src_;
  std::unique_ptr<LogReader> log_;
  StreamKind kind_ = StreamKind::kEmpty;
  std::string source_;
  std::string buf_;
  std::size_t pos_ = 0;
  std::uint64_t base_ = 0;  // stream offset of buf_[0]
  std::size_t scan_ = 0;     // where the newline search resumes
  bool eof_ = false;
  bool gzipped_ = false;
  bool stopped_ = false;     // framing lost (binary) or input ended
  bool skipping_ = false;    // inside an over-long JSON line
  std::uint64_t line_ = 0;
  std::uint64_t count_ = 0;
  std::size_t damage_count_ = 0;
  std::string scratch_;
};

}  // namespace sslkit
