#include "logcut/run.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <functional>
#include <memory>

#include "core/diag.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/signals.hpp"
#include "io/gzip.hpp"
#include "io/log_file.hpp"
#include "io/stream.hpp"
#include "logcut/merge.hpp"
#include "logcut/wire.hpp"
#include "sslkit.pb.h"

namespace sslkit::logcut {
namespace {

// One input: an SSL log read record by record (fast path), or an envelope stream.
class Input final : public ItemSource {
 public:
  Input(const std::string& path, bool deliver_index) : path_(path) {
    auto src = open_input(path);
    StreamKind kind = detect_kind(src->peek(kLogMagic.size()));
    // A file named like a log that is not one: say so, rather than guessing a stream.
    bool log_name = ends_with(path, ".log") || ends_with(path, ".log.gz");
    if (kind == StreamKind::kLog || (log_name && kind != StreamKind::kJson)) {
      LogReaderOptions lo;
      lo.deliver_index = deliver_index;
      log_ = std::make_unique<LogReader>(std::move(src), lo);
      kind_ = StreamKind::kLog;
    } else {
      env_ = std::make_unique<EnvelopeReader>(std::move(src));
      kind_ = env_->kind();
    }
    source_ = "log:" + (path.empty() ? std::string("-") : path);
  }

  bool next(Item& out) override {
    if (log_) {
      // Borrowed from the reader's buffer: no copy unless the cutter keeps it.
      LogRecordView v;
      if (!log_->next_view(v)) return false;
      out.rec.t_ns = v.t_ns;
      out.rec.type = v.type;
      out.rec.offset = v.offset;
      out.borrow(v.payload);
      out.env.reset();
      out.seq = seq_++;
      return true;
    }
    auto env = std::make_shared<Envelope>();
    if (!env_->next(*env)) return false;
    if (!envelope_to_log_record(*env, rec_)) {
      rec_.type = 100 + static_cast<int>(env->payload_case());  // kKindWorld, ...
      rec_.payload.clear();
    }
    out.rec.t_ns = env->t_ns();
    out.rec.type = rec_.type;
    out.rec.offset = 0;
    out.borrow(rec_.payload);  // valid until the next call, like the reader's buffer
    out.seq = seq_++;
    out.env = std::move(env);
    return true;
  }

  StreamKind kind() const { return kind_; }
  LogReader* log() { return log_.get(); }
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }
  std::uint64_t damage() const {
    return log_ ? log_->damage_count() : env_ ? env_->damage_count() : 0;
  }
  std::uint64_t offset() const { return log_ ? log_->offset() : 0; }
  void set_seq(std::uint64_t s) { seq_ = s; }

 private:
  std::string path_;
  std::string source_;
  StreamKind kind_ = StreamKind::kEmpty;
  std::unique_ptr<LogReader> log_;
  std::unique_ptr<EnvelopeReader> env_;
  LogRecord rec_;  // the current envelope as a log record
  std::uint64_t seq_ = 0;
};

std::vector<std::string> normalized_inputs(const std::vector<std::string>& in) {
  if (in.empty()) return {"-"};
  if (std::count(in.begin(), in.end(), "-") > 1) throw UsageError("standard input ('-') can be read only once");
  return in;
}

// Opens every input; one that cannot be read is reported and counted as damage.
std::vector<std::unique_ptr<Input>> open_inputs(const std::vector<std::string>& paths, bool deliver_index,
                                                std::uint64_t& damage) {
  std::vector<std::unique_ptr<Input>> out;
  for (const auto& p : paths) {
    try {
      out.push_back(std::make_unique<Input>(p, deliver_index));
    } catch (const DataError& e) {
      warn(std::string(e.what()) + "; input skipped", e.where().empty() ? p : e.where());
      ++damage;
    }
  }
  if (out.empty())
    throw DataError(paths.size() == 1 ? "no readable input" : "none of the inputs could be read", paths[0]);
  return out;
}

std::uint64_t plain_size(const std::string& path) {
  struct stat st;
  if (path == "-" || ::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return 0;
  return static_cast<std::uint64_t>(st.st_size);
}

// Seeking with the index: the read starts at the latest geometry packet before the
// target (so the first segment still gets it), and the cutter is primed with the
// last referee message before that point, so the result equals reading it all.
struct SeekPlan {
  std::uint64_t offset = 0;     // where to start reading
  std::uint64_t seq = 0;        // record number there
  std::string referee;          // last referee payload before it (empty: none)
  std::int64_t first_t = 0;     // time of the log's first record
};

// `target_of` gives the seek target time from the log's first record time.
std::optional<SeekPlan> plan_seek(LogReader& r, const std::vector<std::uint64_t>& offs,
                                  const std::function<std::int64_t(std::int64_t)>& target_of) {
  if (offs.empty()) return std::nullopt;
  LogRecord rec;
  auto time_at = [&](std::size_t i) {
    r.seek(offs[i]);
    if (!r.next(rec)) throw DataError("the index points past the data", r.name());
    return rec.t_ns;
  };
  SeekPlan plan;
  plan.first_t = time_at(0);
  const std::int64_t target = target_of(plan.first_t);
  // First record at or after the target.
  std::size_t lo = 0, hi = offs.size();
  while (lo < hi) {
    std::size_t mid = lo + (hi - lo) / 2;
    if (time_at(mid) < target) lo = mid + 1;
    else hi = mid;
  }
  const std::size_t i = lo;
  if (i == 0) return std::nullopt;  // nothing to skip
  // Scan back in growing chunks for the latest geometry (per vision type) and a
  // referee message before it.
  constexpr std::size_t kMaxBack = 1u << 17;
  for (std::size_t back = 512;; back *= 2) {
    const std::size_t c = i > back ? i - back : 0;
    r.seek(offs[c]);
    std::optional<std::size_t> geom[2];
    std::string ref_before[2];
    bool ref_before_known[2] = {false, false};
    std::string last_ref;
    bool have_ref = false;
    for (std::size_t j = c; j < i; ++j) {
      if (!r.next(rec)) throw DataError("the index points past the data", r.name());
      if (rec.type == kRefereeType) {
        last_ref = rec.payload;
        have_ref = true;
      } else if (rec.type == kVisionType || rec.type == kLegacyType) {
        VisionScan s = scan_vision(rec.payload, false);
        if (s.ok && s.has_geometry) {
          int k = rec.type == kVisionType ? 1 : 0;
          geom[k] = j;
          ref_before[k] = last_ref;
          ref_before_known[k] = have_ref;
        }
      }
    }
    // The earliest of the latest geometry packets is the start.
    int first = -1;
    for (int k = 0; k < 2; ++k)
      if (geom[k] && (first < 0 || *geom[k] < *geom[first])) first = k;
    const bool at_start = c == 0;
    if (first >= 0 && (ref_before_known[first] || at_start)) {
      plan.offset = offs[*geom[first]];
      plan.seq = *geom[first];
      plan.referee = ref_before[first];
      return plan;
    }
    if (first < 0 && (at_start || back >= kMaxBack)) {
      // No geometry anywhere near: start at the target itself.
      if (!have_ref && !at_start) continue;
      plan.offset = offs[i];
      plan.seq = i;
      plan.referee = last_ref;
      return plan;
    }
    if (at_start) return std::nullopt;
  }
}

class OutputSink : public SegmentSink {
 public:
  OutputSink(const CutRequest& req, OutputFormat fmt, const std::vector<std::string>& inputs,
             const std::vector<std::unique_ptr<Input>>& sources, CutResult& res)
      : req_(req), fmt_(fmt), inputs_(inputs), sources_(sources), res_(res) {
    if (!req.cut.split) open(req.output);
  }

  void begin_segment(int number) override {
    if (req_.cut.split) open(numbered_name(req_.output, number));
  }
  void write(const Item& item) override {
    if (fmt_ == OutputFormat::kLog) {
      if (item.rec.type >= 100) {
        if (res_.not_loggable++ == 0)
          warn("stream messages without a log type (world, plan, commands, feedback, truth) are left out of a log output");
        return;
      }
      log_->write(item.rec.t_ns, item.rec.type, item.payload());
    } else if (item.env) {
      env_->write(*item.env);
    } else {
      const LogRecord* r = &item.rec;
      if (item.borrowed()) {  // the conversion wants a LogRecord: copy the bytes once
        rec_.t_ns = item.rec.t_ns;
        rec_.type = item.rec.type;
        rec_.offset = item.rec.offset;
        rec_.payload.assign(item.payload());
        r = &rec_;
      }
      log_record_to_envelope(*r, sources_[static_cast<std::size_t>(item.input)]->source(), scratch_);
      scratch_.set_seq(item.seq);
      env_->write(scratch_);
    }
  }
  void end_segment() override {
    if (req_.cut.split) commit();
  }
  void finish() {
    if (!req_.cut.split) commit();
  }

 private:
  void open(const std::string& path) {
    GzipOutputOptions go;
    go.file.refuse_inputs = inputs_;
    go.level = req_.gzip_level;
    if (fmt_ == OutputFormat::kLog) {
      LogWriterOptions lo;
      lo.out = go;
      lo.write_index = req_.write_index && !ends_with(path, ".gz") && path != "-";
      log_ = std::make_unique<LogWriter>(path, lo);
    } else {
      EnvelopeWriterOptions eo;
      eo.out = go;
      env_ = std::make_unique<EnvelopeWriter>(path, fmt_ == OutputFormat::kJson ? StreamFormat::kJson : StreamFormat::kPb,
                                              eo);
    }
    path_ = path;
  }
  void commit() {
    if (log_) log_->commit();
    if (env_) env_->commit();
    log_.reset();
    env_.reset();
    res_.outputs.push_back(path_);
  }

  const CutRequest& req_;
  OutputFormat fmt_;
  const std::vector<std::string>& inputs_;
  const std::vector<std::unique_ptr<Input>>& sources_;
  CutResult& res_;
  std::unique_ptr<LogWriter> log_;
  std::unique_ptr<EnvelopeWriter> env_;
  Envelope scratch_;
  LogRecord rec_;  // scratch for the conversion to an envelope
  std::string path_;
};

std::uint64_t total_damage(const std::vector<std::unique_ptr<Input>>& in) {
  std::uint64_t d = 0;
  for (const auto& i : in) d += i->damage();
  return d;
}

}  // namespace

OutputFormat parse_output_format(const std::string& name) {
  if (name == "log") return OutputFormat::kLog;
  if (name == "json" || name == "jsonl") return OutputFormat::kJson;
  if (name == "pb" || name == "binary") return OutputFormat::kPb;
  throw UsageError("unknown output format '" + name + "' (use log, json or pb)");
}

std::optional<OutputFormat> format_from_name(const std::string& path) {
  std::string p = path;
  if (ends_with(p, ".gz")) p.resize(p.size() - 3);
  if (ends_with(p, ".log")) return OutputFormat::kLog;
  if (ends_with(p, ".jsonl") || ends_with(p, ".json")) return OutputFormat::kJson;
  if (ends_with(p, ".pb")) return OutputFormat::kPb;
  return std::nullopt;
}

std::string numbered_name(const std::string& path, int n) {
  char num[16];
  std::snprintf(num, sizeof num, "-%03d", n);
  std::size_t slash = path.rfind('/');
  std::size_t base = slash == std::string::npos ? 0 : slash + 1;
  // The suffix starts at the first '.' of the file name (".log.gz"), not counting a leading dot.
  std::size_t dot = path.find('.', base + 1);
  if (dot == std::string::npos) return path + num;
  return path.substr(0, dot) + num + path.substr(dot);
}

CutResult run_cut(const CutRequest& req) {
  CutResult res;
  const auto paths = normalized_inputs(req.inputs);
  // Usage first: nothing is opened before the request is known to be sound.
  if (req.cut.split && req.output == "-") throw UsageError("--split needs an output file name, not stdout");
  for (const auto& p : paths)
    if (same_file(p, req.output))
      throw UsageError("the output would overwrite an input", req.output);
  std::optional<OutputFormat> fmt = req.format;
  if (!fmt && req.output != "-") {
    fmt = format_from_name(req.output);
    if (!fmt)
      throw UsageError("cannot tell the output format from the name (use .log, .log.gz, .jsonl or .pb, or --format)",
                       req.output);
  }

  auto inputs = open_inputs(paths, false, res.damage);
  if (!fmt) {  // stdout: same kind as the first input
    StreamKind k = inputs[0]->kind();
    fmt = k == StreamKind::kJson ? OutputFormat::kJson : k == StreamKind::kPb ? OutputFormat::kPb : OutputFormat::kLog;
  }

  Cutter* cutter_ptr = nullptr;
  OutputSink sink(req, *fmt, paths, inputs, res);
  Cutter cutter(req.cut, sink);
  cutter_ptr = &cutter;

  // Seek with the index where --from allows it (plain log files only).
  if (req.use_index && req.cut.from) {
    std::optional<std::int64_t> start;
    for (auto& in : inputs) {
      LogReader* r = in->log();
      if (!r || !r->seekable() || in->path() == "-") continue;
      std::optional<std::vector<std::uint64_t>> offs;
      try {
        offs = read_index(in->path(), req.max_index_entries);
      } catch (const DataError& e) {
        warn(std::string(e.what()) + "; reading without it", e.where());
      }
      if (!offs) continue;
      std::optional<SeekPlan> plan;
      try {
        plan = plan_seek(*r, *offs, [&](std::int64_t first) { return *cutter_ptr->seek_time(first); });
      } catch (const DataError& e) {  // an index that does not match the data: read it all
        warn(std::string(e.what()) + "; reading without the index", e.where());
        plan.reset();
      }
      if (!plan) {
        r->seek((*offs)[0]);
        continue;
      }
      r->seek(plan->offset);
      in->set_seq(plan->seq);
      if (!plan->referee.empty()) cutter.prime_referee(plan->referee);
      start = start ? std::min(*start, plan->first_t) : plan->first_t;
      res.seeked.push_back(in->path());
    }
    if (start) cutter.set_log_start(*start);
  }

  std::vector<ItemSource*> srcs;
  std::uint64_t total = 0;
  for (auto& in : inputs) {
    srcs.push_back(in.get());
    std::string p = in->path();
    if (in->kind() == StreamKind::kLog && !ends_with(p, ".gz")) total += plain_size(p);
  }
  Merger merger(srcs);
  Progress progress("cut", total, "B");
  Item item;
  std::uint64_t n = 0;
  // One input (the common case) is read directly: no merge, no virtual calls.
  Input* const single = inputs.size() == 1 ? inputs[0].get() : nullptr;
  while (single ? single->next(item) : merger.next(item)) {
    cutter.push(item);
    if (cutter.done()) break;
    if ((++n & 0xfff) == 0) {
      if (stop_requested()) break;
      if (req.progress) {
        std::uint64_t done = 0;
        for (auto& in : inputs) done += in->offset();
        progress.update(done);
      }
    }
  }
  cutter.finish();
  sink.finish();
  progress.finish();
  res.stats = cutter.stats();
  res.damage += total_damage(inputs);
  if (!req.cut.team.empty() && !res.stats.team_seen)
    warn("team '" + req.cut.team + "' does not appear in any referee message");
  if (res.stats.segments == 0) note("nothing matched the filters; the output has no messages");
  return res;
}

LogInfo run_info(const std::vector<std::string>& in_paths, bool progress_on) {
  const auto paths = normalized_inputs(in_paths);
  std::uint64_t damage = 0;
  auto inputs = open_inputs(paths, true, damage);
  std::vector<ItemSource*> srcs;
  std::uint64_t total = 0;
  for (auto& in : inputs) {
    srcs.push_back(in.get());
    if (in->kind() == StreamKind::kLog && !ends_with(in->path(), ".gz")) total += plain_size(in->path());
  }
  Merger merger(srcs);
  InfoCollector ic;
  Progress progress("info", total, "B");
  Item item;
  std::uint64_t n = 0;
  while (merger.next(item)) {
    ic.add(item);
    if ((++n & 0xfff) == 0) {
      if (stop_requested()) break;
      if (progress_on) {
        std::uint64_t done = 0;
        for (auto& in : inputs) done += in->offset();
        progress.update(done);
      }
    }
  }
  progress.finish();
  LogInfo info = ic.result();
  for (const auto& p : paths) info.inputs.push_back(p);
  info.damage_count = damage + total_damage(inputs);
  for (auto& in : inputs)
    if (LogReader* r = in->log())
      for (const auto& d : r->damage())
        if (info.damage.size() < 20) info.damage.push_back(d.what + " (" + d.where() + ")");
  return info;
}

std::uint64_t run_index(const std::string& path) {
  if (path == "-") throw UsageError("index needs a file (it appends to it), not stdin");
  return append_index(path);
}

}  // namespace sslkit::logcut
