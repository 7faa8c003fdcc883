#include "io/source.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/stat.h>

#include <cerrno>
#include <set>

#include "core/diag.hpp"
#include "core/error.hpp"
#include "core/time.hpp"
#include "grSim_Robotstatus.pb.h"
#include "io/udp.hpp"
#include "ssl_simulation_robot_feedback.pb.h"

namespace sslkit {

DatagramKind parse_datagram_kind(std::string_view name) {
  if (name == "envelope") return DatagramKind::kEnvelope;
  if (name == "vision") return DatagramKind::kVision;
  if (name == "vision_legacy") return DatagramKind::kVisionLegacy;
  if (name == "referee") return DatagramKind::kReferee;
  if (name == "tracked") return DatagramKind::kTracked;
  if (name == "grsim_status") return DatagramKind::kGrsimStatus;
  if (name == "sim_feedback") return DatagramKind::kSimFeedback;
  throw UsageError("unknown datagram kind '" + std::string(name) +
                   "' (expected envelope, vision, vision_legacy, referee, tracked, grsim_status or sim_feedback)");
}

const char* datagram_kind_name(DatagramKind k) {
  switch (k) {
    case DatagramKind::kEnvelope: return "envelope";
    case DatagramKind::kVision: return "vision";
    case DatagramKind::kVisionLegacy: return "vision_legacy";
    case DatagramKind::kReferee: return "referee";
    case DatagramKind::kTracked: return "tracked";
    case DatagramKind::kGrsimStatus: return "grsim_status";
    case DatagramKind::kSimFeedback: return "sim_feedback";
  }
  return "?";
}

bool decode_datagram(DatagramKind kind, std::string_view bytes, Envelope& env, std::string* error, int team) {
  env.Clear();
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    env.Clear();
    return false;
  };
  if (bytes.empty()) return fail("empty datagram");
  if (bytes.size() > kMaxDatagram) return fail("datagram larger than UDP allows");
  const char* p = bytes.data();
  int n = static_cast<int>(bytes.size());
  // ParsePartial + IsInitialized: strict, without protobuf's ERROR line on stderr.
  auto strict = [p, n](auto* m) { return m->ParsePartialFromArray(p, n) && m->IsInitialized(); };
  // Official messages are parsed strictly (required fields present): a datagram
  // missing them on a vision or referee port is garbage, not data.
  switch (kind) {
    case DatagramKind::kEnvelope:
      if (!env.ParsePartialFromArray(p, n)) return fail("not an sslkit.Envelope");
      return true;
    case DatagramKind::kVision:
      if (!strict(env.mutable_vision())) return fail("not an SSL_WrapperPacket");
      return true;
    case DatagramKind::kVisionLegacy:
      if (!strict(env.mutable_vision_legacy())) return fail("not a legacy SSL_WrapperPacket");
      return true;
    case DatagramKind::kReferee:
      if (!strict(env.mutable_referee())) return fail("not a Referee message");
      return true;
    case DatagramKind::kTracked:
      if (!strict(env.mutable_tracked())) return fail("not a TrackerWrapperPacket");
      return true;
    case DatagramKind::kGrsimStatus: {
      Robots_Status st;
      if (!strict(&st)) return fail("not a grSim Robots_Status");
      auto* fb = env.mutable_feedback();
      for (const auto& r : st.robots_status()) {
        if (r.robot_id() < 0) return fail("negative robot_id " + std::to_string(r.robot_id()));
        auto* f = fb->add_feedback();
        f->set_id(static_cast<std::uint32_t>(r.robot_id()));
        if (team == BLUE || team == YELLOW) f->set_team(static_cast<Team>(team));
        f->set_ball_in_barrier(r.infrared());
      }
      return true;
    }
    case DatagramKind::kSimFeedback: {
      RobotControlResponse resp;
      if (!strict(&resp)) return fail("not a RobotControlResponse");
      auto* fb = env.mutable_feedback();
      for (const auto& r : resp.feedback()) {
        auto* f = fb->add_feedback();
        f->set_id(r.id());
        if (team == BLUE || team == YELLOW) f->set_team(static_cast<Team>(team));
        if (r.has_dribbler_ball_contact()) f->set_dribbler_ball_contact(r.dribbler_ball_contact());
      }
      return true;
    }
  }
  return fail("unknown datagram kind");
}

std::string encode_datagram(const Envelope& env) {
  switch (env.payload_case()) {
    case Envelope::kVision: return env.vision().SerializePartialAsString();
    case Envelope::kReferee: return env.referee().SerializePartialAsString();
    case Envelope::kTracked: return env.tracked().SerializePartialAsString();
    case Envelope::kVisionLegacy: return env.vision_legacy().SerializePartialAsString();
    case Envelope::kRaw: return env.raw().data();
    default: return env.SerializePartialAsString();
  }
}

namespace {

// ---- sources -------------------------------------------------------------------

class StreamSource : public MessageSource {
 public:
  StreamSource(std::unique_ptr<FdSource> file, EnvelopeReaderOptions opts)
      : file_(std::move(file)), name_(file_->name()), fd_(file_->fd()), opts_(std::move(opts)) {
    struct stat st {};
    regular_ = ::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode);
  }
  Status next(Envelope& env, int timeout_ms) override {
    if (ended_) return Status::kEnd;
    if (!ready() && timeout_ms >= 0) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, timeout_ms) <= 0) return Status::kTimeout;
    }
    // Opened lazily: detection peeks at the first bytes, which would block a
    // multiplexing tool on an idle pipe.
    if (!reader_) reader_ = std::make_unique<EnvelopeReader>(std::move(file_), opts_);
    if (!reader_->next(env)) {
      ended_ = true;
      return Status::kEnd;
    }
    ++count_;
    return Status::kMessage;
  }
  int poll_fd() const override { return fd_; }
  bool ready() const override { return !ended_ && (regular_ || (reader_ && reader_->buffered())); }
  bool ended() const override { return ended_; }
  bool damaged() const override { return reader_ && reader_->damaged(); }
  const std::string& name() const override { return name_; }

 private:
  std::unique_ptr<FdSource> file_;
  std::string name_;
  int fd_;
  EnvelopeReaderOptions opts_;
  std::unique_ptr<EnvelopeReader> reader_;
  bool regular_ = false;
  bool ended_ = false;
};

class UdpSource : public MessageSource {
 public:
  UdpSource(const Endpoint& ep, SourceOptions opts) : rx_(ep), opts_(std::move(opts)) {
    // The port tells grSim / simulator feedback which team it is about.
    if (ep.port == 30011 || ep.port == 10301) team_ = BLUE;
    if (ep.port == 30012 || ep.port == 10302) team_ = YELLOW;
  }
  Status next(Envelope& env, int timeout_ms) override {
    std::int64_t deadline = timeout_ms < 0 ? -1 : monotonic_ns() + std::int64_t{timeout_ms} * 1000000;
    for (;;) {
      int wait = timeout_ms < 0 ? -1 : static_cast<int>(std::max<std::int64_t>(0, (deadline - monotonic_ns()) / 1000000));
      sockaddr_in from{};
      if (!rx_.receive(data_, wait, &from)) return Status::kTimeout;
      std::int64_t t = now_ns();
      std::string err;
      if (decode_datagram(opts_.kind, data_, env, &err, team_)) {
        if (opts_.kind != DatagramKind::kEnvelope || !env.has_t_ns()) env.set_t_ns(t);
        if (opts_.kind != DatagramKind::kEnvelope || !env.has_source()) env.set_source(rx_.endpoint().text);
        if (opts_.kind != DatagramKind::kEnvelope) env.set_seq(count_);
        ++count_;
        return Status::kMessage;
      }
      garbage(err, from);
      if (timeout_ms == 0) return Status::kTimeout;
    }
  }
  int poll_fd() const override { return rx_.fd(); }
  bool ready() const override { return false; }
  bool ended() const override { return false; }
  bool damaged() const override { return garbage_total_ > 0; }
  const std::string& name() const override { return rx_.endpoint().text; }

 private:
  void garbage(const std::string& err, const sockaddr_in& from) {
    ++garbage_total_;
    ++garbage_unreported_;
    std::string who = std::string(inet_ntoa(from.sin_addr)) + ":" + std::to_string(ntohs(from.sin_port));
    if (garbage_total_ <= static_cast<std::uint64_t>(opts_.report_first)) {
      warn("garbage datagram skipped: " + err + " (" + std::to_string(data_.size()) + " bytes from " + who + ", expected " +
               datagram_kind_name(opts_.kind) + ")",
           rx_.endpoint().text);
      garbage_unreported_ = 0;
      last_report_ = monotonic_ns();
      return;
    }
    std::int64_t now = monotonic_ns();
    if (static_cast<double>(now - last_report_) * 1e-9 >= opts_.report_every_s) {
      warn(std::to_string(garbage_unreported_) + " more garbage datagrams skipped (" + std::to_string(garbage_total_) +
               " in total; last from " + who + ": " + err + ")",
           rx_.endpoint().text);
      garbage_unreported_ = 0;
      last_report_ = now;
    }
  }
  UdpReceiver rx_;
  SourceOptions opts_;
  std::string data_;
  int team_ = 0;
  std::uint64_t garbage_total_ = 0, garbage_unreported_ = 0;
  std::int64_t last_report_ = 0;
};

// ---- sinks ----------------------------------------------------------------------

class StreamSink : public MessageSink {
 public:
  StreamSink(const std::string& path, const SinkOptions& o)
      : w_(path, format_for(path, o.format), EnvelopeWriterOptions{o.flush_each, o.out}) {}
  static StreamFormat format_for(const std::string& path, std::optional<StreamFormat> given) {
    if (given) return *given;
    if (ends_with(path, ".pb") || ends_with(path, ".pb.gz")) return StreamFormat::kPb;
    return StreamFormat::kJson;
  }
  void write(const Envelope& env) override {
    w_.write(env);
    ++count_;
  }
  void flush() override { w_.flush(); }
  void commit() override { w_.commit(); }
  const std::string& name() const override { return w_.name(); }

 private:
  EnvelopeWriter w_;
};

class LogSink : public MessageSink {
 public:
  LogSink(const std::string& path, const SinkOptions& o) : w_(path, LogWriterOptions{o.out, false}) {}
  void write(const Envelope& env) override {
    std::string why;
    if (!envelope_to_log_record(env, rec_, &why)) {
      ++skipped_;
      if (warned_.insert(env.payload_case()).second) warn(why + "; such envelopes are not written to the log", name());
      return;
    }
    w_.write(rec_);
    ++count_;
  }
  void flush() override { w_.flush(); }
  void commit() override { w_.commit(); }
  const std::string& name() const override { return w_.name(); }

 private:
  LogWriter w_;
  LogRecord rec_;
  std::set<int> warned_;
};

class UdpSink : public MessageSink {
 public:
  explicit UdpSink(const Endpoint& ep) : tx_(ep) {}
  void write(const Envelope& env) override {
    std::string d = encode_datagram(env);
    if (d.size() > kMaxDatagram) {
      ++skipped_;
      warn("envelope of " + std::to_string(d.size()) + " bytes does not fit in a UDP datagram; skipped", name());
      return;
    }
    if (tx_.send(d))
      ++count_;
    else
      ++skipped_;  // socket buffer full: real-time data is dropped, not queued
  }
  void flush() override {}
  void commit() override {}
  const std::string& name() const override { return tx_.endpoint().text; }

 private:
  UdpSender tx_;
};

}  // namespace

std::unique_ptr<MessageSource> MessageSource::open(const std::string& uri, SourceOptions opts, std::string_view option) {
  Endpoint ep = parse_endpoint(uri, option);
  switch (ep.kind) {
    case EndpointKind::kStdio: return std::make_unique<StreamSource>(open_file("-"), std::move(opts.reader));
    case EndpointKind::kFile: return std::make_unique<StreamSource>(open_file(ep.path), std::move(opts.reader));
    case EndpointKind::kUdp: return std::make_unique<UdpSource>(ep, std::move(opts));
    default:
      throw UsageError(std::string(endpoint_kind_name(ep.kind)) +
                           " endpoints are not message inputs (use -, a file or udp://HOST:PORT)",
                       option.empty() ? uri : std::string(option) + " " + uri);
  }
}

std::unique_ptr<MessageSink> MessageSink::open(const std::string& uri, SinkOptions opts, std::string_view option) {
  Endpoint ep = parse_endpoint(uri, option);
  switch (ep.kind) {
    case EndpointKind::kStdio: return std::make_unique<StreamSink>("-", opts);
    case EndpointKind::kFile:
      if (ends_with(ep.path, ".log") || ends_with(ep.path, ".log.gz")) return std::make_unique<LogSink>(ep.path, opts);
      return std::make_unique<StreamSink>(ep.path, opts);
    case EndpointKind::kUdp: return std::make_unique<UdpSink>(ep);
    default:
      throw UsageError(std::string(endpoint_kind_name(ep.kind)) +
                           " endpoints take radio/simulator packets encoded by ssl-radio, not envelopes",
                       option.empty() ? uri : std::string(option) + " " + uri);
  }
}

int poll_sources(const std::vector<MessageSource*>& sources, int timeout_ms) {
  thread_local std::size_t rr = 0;  // round-robin start
  const std::size_t n = sources.size();
  bool all_ended = true;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t i = (rr + k) % n;
    if (sources[i]->ended()) continue;
    all_ended = false;
    if (sources[i]->ready()) {
      rr = i + 1;
      return static_cast<int>(i);
    }
  }
  if (all_ended) return kAllEnded;
  std::vector<pollfd> fds;
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < n; ++i) {
    if (sources[i]->ended() || sources[i]->poll_fd() < 0) continue;
    fds.push_back({sources[i]->poll_fd(), POLLIN, 0});
    idx.push_back(i);
  }
  if (fds.empty()) return -1;
  int r = ::poll(fds.data(), fds.size(), timeout_ms);
  if (r <= 0) return -1;
  for (std::size_t k = 0; k < fds.size(); ++k) {
    std::size_t j = (rr + k) % fds.size();
    if (fds[j].revents & (POLLIN | POLLHUP | POLLERR)) {
      rr = idx[j] + 1;
      return static_cast<int>(idx[j]);
    }
  }
  return -1;
}

}  // namespace sslkit
