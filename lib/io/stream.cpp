#include "io/stream.hpp"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/type.pb.h>
#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/type_resolver.h>
#include <google/protobuf/util/type_resolver_util.h>
#include <sys/stat.h>

#include <cstring>
#include <map>
#include <mutex>

#include "core/diag.hpp"
#include "core/error.hpp"

namespace sslkit {
namespace {

namespace pbu = google::protobuf::util;

constexpr std::size_t kChunk = 64 * 1024;

// JSON goes through a type resolver on the binary form so that messages with
// unset proto2 `required` fields (partial data from the field) convert both ways
// instead of failing an initialization check.
// protobuf's JSON parser insists on proto2 required fields; this resolver presents
// them as optional (the wire format is the same), so partial messages round-trip.
class LenientResolver : public pbu::TypeResolver {
 public:
  explicit LenientResolver(pbu::TypeResolver* inner) : inner_(inner) {}
  // Resolved types are cached: the converters ask for every nested type on every
  // call, and building a Type from descriptors dominates the cost otherwise.
  pbu::Status ResolveMessageType(const std::string& url, google::protobuf::Type* type) override {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = types_.find(url);
    if (it == types_.end()) {
      google::protobuf::Type t;
      auto st = inner_->ResolveMessageType(url, &t);
      if (!st.ok()) return st;
      for (auto& f : *t.mutable_fields())
        if (f.cardinality() == google::protobuf::Field::CARDINALITY_REQUIRED)
          f.set_cardinality(google::protobuf::Field::CARDINALITY_OPTIONAL);
      it = types_.emplace(url, std::move(t)).first;
    }
    *type = it->second;
    return pbu::Status();
  }
  pbu::Status ResolveEnumType(const std::string& url, google::protobuf::Enum* e) override {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = enums_.find(url);
    if (it == enums_.end()) {
      google::protobuf::Enum en;
      auto st = inner_->ResolveEnumType(url, &en);
      if (!st.ok()) return st;
      it = enums_.emplace(url, std::move(en)).first;
    }
    *e = it->second;
    return pbu::Status();
  }

 private:
  std::unique_ptr<pbu::TypeResolver> inner_;
  std::mutex mu_;
  std::map<std::string, google::protobuf::Type> types_;
  std::map<std::string, google::protobuf::Enum> enums_;
};

pbu::TypeResolver* resolver() {
  static pbu::TypeResolver* r = [] {
    Envelope::descriptor();  // make sure the generated pool holds our files
    return new LenientResolver(pbu::NewTypeResolverForDescriptorPool(
        "type.googleapis.com", google::protobuf::DescriptorPool::generated_pool()));
  }();
  return r;
}
const std::string& envelope_url() {
  static const std::string url = "type.googleapis.com/sslkit.Envelope";
  return url;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

}  // namespace

StreamFormat parse_format(std::string_view name) {
  if (name == "json" || name == "jsonl") return StreamFormat::kJson;
  if (name == "pb" || name == "binary") return StreamFormat::kPb;
  throw UsageError("unknown stream format '" + std::string(name) + "' (expected json or pb)", "--format");
}

const char* format_name(StreamFormat f) { return f == StreamFormat::kJson ? "json" : "pb"; }

const char* kind_name(StreamKind k) {
  switch (k) {
    case StreamKind::kEmpty: return "empty";
    case StreamKind::kLog: return "SSL log";
    case StreamKind::kJson: return "JSON Lines";
    case StreamKind::kPb: return "binary";
  }
  return "?";
}

StreamKind detect_kind(std::string_view head) {
  if (head.empty()) return StreamKind::kEmpty;
  if (head.substr(0, kLogMagic.size()) == kLogMagic) return StreamKind::kLog;
  if (head[0] == '{' && (head.size() == 1 || head[1] == '"' || head[1] == '}' || is_space(head[1])))
    return StreamKind::kJson;
  return StreamKind::kPb;
}

std::string envelope_to_json(const Envelope& env) {
  std::string bin, json;
  env.SerializePartialToString(&bin);
  pbu::JsonPrintOptions o;
  o.preserve_proto_field_names = true;  // snake_case, as in the .proto files and ssl-go-tools
  o.add_whitespace = false;             // one envelope per line
  auto st = pbu::BinaryToJsonString(resolver(), envelope_url(), bin, &json, o);
  if (!st.ok()) throw Error("cannot convert an envelope to JSON: " + std::string(st.message()));
  return json;
}

bool envelope_from_json(std::string_view json, Envelope& env, std::string* error) {
  std::string bin;
  pbu::JsonParseOptions o;
  o.ignore_unknown_fields = false;  // a typo in a field name is an error, not silence
  auto st = pbu::JsonToBinaryString(resolver(), envelope_url(), std::string(json), &bin, o);
  if (!st.ok()) {
    if (error) *error = std::string(st.message());
    return false;
  }
  env.Clear();
  if (!env.ParsePartialFromString(bin)) {
    if (error) *error = "converted JSON did not parse as an envelope";
    return false;
  }
  return true;
}

namespace {
// Strict parse (required fields present) without protobuf's ERROR log line on
// stderr: ParseFromString logs missing required fields, which would break the
// tools' one-line `TOOL: warning: ...` format.
template <class M>
bool parse_strict(M* m, const std::string& bytes) {
  return m->ParsePartialFromString(bytes) && m->IsInitialized();
}
}  // namespace

void log_record_to_envelope(const LogRecord& rec, const std::string& source, Envelope& env) {
  env.Clear();
  env.set_t_ns(rec.t_ns);
  env.set_source(source);
  bool ok = false;
  switch (rec.type) {
    case static_cast<int>(LogType::kVision2014): ok = parse_strict(env.mutable_vision(), rec.payload); break;
    case static_cast<int>(LogType::kRefbox2013): ok = parse_strict(env.mutable_referee(), rec.payload); break;
    case static_cast<int>(LogType::kTracker2020): ok = parse_strict(env.mutable_tracked(), rec.payload); break;
    case static_cast<int>(LogType::kVision2010): ok = parse_strict(env.mutable_vision_legacy(), rec.payload); break;
    default: break;
  }
  if (!ok) {
    // Unknown type, or bytes that are not what the type says (e.g. 2018 type-5
    // remote-control data): keep them verbatim so nothing is lost.
    auto* raw = env.mutable_raw();
    raw->set_log_type(rec.type);
    raw->set_data(rec.payload);
  }
}

int log_type_of(const Envelope& env) {
  switch (env.payload_case()) {
    case Envelope::kVision: return static_cast<int>(LogType::kVision2014);
    case Envelope::kReferee: return static_cast<int>(LogType::kRefbox2013);
    case Envelope::kTracked: return static_cast<int>(LogType::kTracker2020);
    case Envelope::kVisionLegacy: return static_cast<int>(LogType::kVision2010);
    case Envelope::kRaw: return env.raw().log_type();
    default: return -1;
  }
}

const char* payload_name(const Envelope& env) {
  switch (env.payload_case()) {
    case Envelope::kVision: return "vision";
    case Envelope::kReferee: return "referee";
    case Envelope::kTracked: return "tracked";
    case Envelope::kWorld: return "world";
    case Envelope::kPlan: return "plan";
    case Envelope::kCommands: return "commands";
    case Envelope::kFeedback: return "feedback";
    case Envelope::kVisionLegacy: return "vision_legacy";
    case Envelope::kTruth: return "truth";
    case Envelope::kRaw: return "raw";
    case Envelope::PAYLOAD_NOT_SET: return "none";
  }
  return "unknown";
}

bool envelope_to_log_record(const Envelope& env, LogRecord& rec, std::string* why) {
  rec.t_ns = env.t_ns();
  rec.offset = 0;
  switch (env.payload_case()) {
    case Envelope::kVision: env.vision().SerializePartialToString(&rec.payload); break;
    case Envelope::kReferee: env.referee().SerializePartialToString(&rec.payload); break;
    case Envelope::kTracked: env.tracked().SerializePartialToString(&rec.payload); break;
    case Envelope::kVisionLegacy: env.vision_legacy().SerializePartialToString(&rec.payload); break;
    case Envelope::kRaw: rec.payload = env.raw().data(); break;
    default:
      if (why)
        *why = std::string("a '") + payload_name(env) +
               "' envelope has no SSL log message type (only vision, referee, tracked, vision_legacy and raw do)";
      return false;
  }
  rec.type = log_type_of(env);
  return true;
}

// ---- writer --------------------------------------------------------------------------

namespace {
bool path_is_regular_output(const std::string& path) {
  struct stat st {};
  if (path == "-") return ::fstat(1, &st) == 0 && S_ISREG(st.st_mode);
  return ::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode);  // new files are regular
}
}  // namespace

EnvelopeWriter::EnvelopeWriter(std::unique_ptr<ByteSink> sink, StreamFormat format, bool flush_each)
    : sink_(std::move(sink)), format_(format), flush_each_(flush_each) {}

EnvelopeWriter::EnvelopeWriter(const std::string& path, StreamFormat format, EnvelopeWriterOptions opts)
    : EnvelopeWriter(open_output(path, opts.out), format,
                     opts.flush_each.value_or(!path_is_regular_output(path))) {}

void EnvelopeWriter::write(const Envelope& env) {
  if (format_ == StreamFormat::kJson) {
    scratch_ = envelope_to_json(env);
    scratch_.push_back('\n');
    sink_->write(scratch_);
  } else {
    scratch_.clear();
    env.SerializePartialToString(&scratch_);
    std::uint8_t len[10];
    auto* end = google::protobuf::io::CodedOutputStream::WriteVarint32ToArray(
        static_cast<std::uint32_t>(scratch_.size()), len);
    sink_->write(len, static_cast<std::size_t>(end - len));
    sink_->write(scratch_);
  }
  ++count_;
  if (flush_each_) sink_->flush();
}

void EnvelopeWriter::flush() { sink_->flush(); }
void EnvelopeWriter::commit() { sink_->commit(); }

// ---- reader --------------------------------------------------------------------------

std::string StreamDamage::where() const {
  if (line > 0) return file + ": line " + std::to_string(line);
  if (end > offset) return file + ": bytes " + std::to_string(offset) + ".." + std::to_string(end);
  return file + ": offset " + std::to_string(offset);
}

EnvelopeReader::EnvelopeReader(const std::string& path, EnvelopeReaderOptions opts)
    : EnvelopeReader(std::unique_ptr<ByteSource>(open_file(path)), std::move(opts)) {}

EnvelopeReader::EnvelopeReader(std::unique_ptr<ByteSource> src, EnvelopeReaderOptions opts)
    : opts_(std::move(opts)) {
  // A gzip stream broken in its very first bytes throws DataError here: there is
  // nothing before the damage to deliver.
  auto peek = std::make_unique<PeekSource>(std::move(src));
  gzipped_ = is_gzip_magic(peek->peek(2));
  src_ = auto_decompress(std::move(peek));
  kind_ = detect_kind(src_->peek(kLogMagic.size()));
  source_ = opts_.source.empty() ? "log:" + src_->name() : opts_.source;
  if (kind_ == StreamKind::kLog) {
    LogReaderOptions lo = opts_.log;
    lo.on_damage = [this](const LogDamage& d) {
      StreamDamage s;
      s.file = d.file;
      s.offset = d.begin;
      s.end = d.end;
      s.what = d.what;
      report(std::move(s));
    };
    log_ = std::make_unique<LogReader>(std::move(src_), std::move(lo));
  }
}

EnvelopeReader::~EnvelopeReader() = default;

const std::string& EnvelopeReader::name() const { return log_ ? log_->name() : src_->name(); }

int EnvelopeReader::poll_fd() const { return log_ ? log_->poll_fd() : src_->poll_fd(); }

bool EnvelopeReader::buffered() const {
  if (stopped_) return false;
  if (gzipped_) return true;  // zlib may hold output we cannot see
  if (log_) return log_->buffered();
  return buf_.size() > pos_;
}

void EnvelopeReader::report(StreamDamage d) {
  ++damage_count_;
  if (opts_.on_damage)
    opts_.on_damage(d);
  else
    warn(d.what, d.where());
}

std::size_t EnvelopeReader::fill(std::size_t want) {
  while (buf_.size() - pos_ < want && !eof_) {
    if (pos_ > 0 && pos_ >= buf_.size() / 2) {  // drop consumed bytes before growing
      buf_.erase(0, pos_);
      base_ += pos_;
      scan_ -= std::min(scan_, pos_);
      pos_ = 0;
    }
    std::size_t old = buf_.size();
    // Fixed-size reads: a length prefix claiming megabytes allocates only as the
    // bytes really arrive.
    std::size_t chunk = kChunk;
    buf_.resize(old + chunk);
    std::size_t r = 0;
    try {
      r = src_->read(buf_.data() + old, chunk);
    } catch (const DataError& e) {
      buf_.resize(old);
      eof_ = true;
      StreamDamage d;
      d.file = name();
      d.offset = base_ + old;
      d.what = e.message();
      report(std::move(d));
      break;
    }
    buf_.resize(old + r);
    if (r == 0) eof_ = true;
  }
  return buf_.size() - pos_;
}

bool EnvelopeReader::next(Envelope& env) {
  if (stopped_) return false;
  bool ok = false;
  switch (kind_) {
    case StreamKind::kEmpty: ok = false; break;
    case StreamKind::kLog: {
      LogRecord rec;
      ok = log_->next(rec);
      if (ok) {
        log_record_to_envelope(rec, source_, env);
        env.set_seq(count_);
      }
      break;
    }
    case StreamKind::kJson: ok = next_json(env); break;
    case StreamKind::kPb: ok = next_pb(env); break;
  }
  if (ok)
    ++count_;
  else
    stopped_ = true;
  return ok;
}

bool EnvelopeReader::next_json(Envelope& env) {
  for (;;) {
    std::size_t nl = buf_.find('\n', std::max(scan_, pos_));
    if (nl == std::string::npos) {
      scan_ = buf_.size();
      if (skipping_) {  // inside an over-long line: drop what we have, keep looking
        base_ += buf_.size();
        buf_.clear();
        pos_ = scan_ = 0;
      } else if (buf_.size() - pos_ > opts_.max_line) {
        StreamDamage d{name(), base_ + pos_, line_ + 1, 0,
                       "JSON line longer than the cap of " + std::to_string(opts_.max_line) + " bytes; skipped"};
        report(std::move(d));
        skipping_ = true;
        continue;
      }
      if (eof_) {
        if (skipping_ || pos_ >= buf_.size()) return false;
        nl = buf_.size();  // a last line without newline
      } else {
        fill(buf_.size() - pos_ + 1);
        continue;
      }
    }
    std::uint64_t at = base_ + pos_;
    std::string_view line(buf_.data() + pos_, nl - pos_);
    pos_ = std::min(nl + 1, buf_.size());
    scan_ = pos_;
    ++line_;
    if (skipping_) {
      skipping_ = false;
      continue;
    }
    if (line.size() > opts_.max_line) {
      report({name(), at, line_, 0,
              "JSON line longer than the cap of " + std::to_string(opts_.max_line) + " bytes; skipped"});
      continue;
    }
    while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
    std::size_t first = 0;
    while (first < line.size() && is_space(line[first])) ++first;
    if (first == line.size()) continue;  // blank lines are allowed
    std::string err;
    if (envelope_from_json(line.substr(first), env, &err)) return true;
    StreamDamage d{name(), at, line_, 0, "bad JSON envelope: " + err + "; line skipped"};
    report(std::move(d));
  }
}

bool EnvelopeReader::next_pb(Envelope& env) {
  for (;;) {
    std::size_t avail = fill(10);
    std::uint64_t at = base_ + pos_;
    if (avail == 0) return false;
    // Base-128 varint length, at most 5 bytes for 32 bits.
    std::uint64_t size = 0;
    std::size_t vlen = 0;
    bool done = false;
    while (vlen < avail && vlen < 10) {
      auto b = static_cast<unsigned char>(buf_[pos_ + vlen]);
      if (vlen < 9) size |= static_cast<std::uint64_t>(b & 0x7f) << (7 * vlen);
      ++vlen;
      if (!(b & 0x80)) {
        done = true;
        break;
      }
    }
    if (!done) {
      std::string what = vlen >= 10 ? "invalid length prefix (varint longer than 10 bytes)"
                                    : "truncated length prefix at the end of the stream";
      report({name(), at, 0, at + avail, what + "; stopping"});
      return false;
    }
    if (size > opts_.max_message) {
      // The framing cannot be trusted past a bad length: stop rather than guess.
      report({name(), at, 0, 0,
              "message length " + std::to_string(size) + " exceeds the cap of " + std::to_string(opts_.max_message) +
                  " bytes (corrupt stream?); stopping"});
      return false;
    }
    std::size_t total = vlen + static_cast<std::size_t>(size);
    avail = fill(total);
    if (avail < total) {
      report({name(), at, 0, at + avail,
              "truncated message: length prefix says " + std::to_string(size) + " bytes, only " +
                  std::to_string(avail - vlen) + " present"});
      pos_ = buf_.size();
      return false;
    }
    const char* p = buf_.data() + pos_ + vlen;
    pos_ += total;
    env.Clear();
    if (env.ParsePartialFromArray(p, static_cast<int>(size))) return true;
    report({name(), at, 0, at + total, "message does not parse as an sslkit.Envelope; skipped"});
  }
}

}  // namespace sslkit
