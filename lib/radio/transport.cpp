// Text records and the serial base-station link.
#include "radio/transport.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <poll.h>
#include <unistd.h>

#include "core/error.hpp"
#include "io/bytes.hpp"
#include "io/serial.hpp"
#include "sslkit.pb.h"

namespace sslkit::radio {

// ---- text records --------------------------------------------------------------------------

std::string format_record(const Cycle& c, const OutCommand& o, std::int64_t t0_ns) {
  const Command a = to_air(o);
  char kick[48] = "none";
  if (a.trigger != Trigger::Off)
    std::snprintf(kick, sizeof kick, "%s:%.2f@%s", a.kick_mode == KickMode::Chip ? "chip" : "flat",
                  static_cast<double>(kick_speed_from_air(a.kick_speed)),
                  a.trigger == Trigger::OnBarrier ? "barrier" : "now");
  std::string flags;
  auto add = [&](bool on, const char* name) {
    if (!on) return;
    if (!flags.empty()) flags += ',';
    flags += name;
  };
  add(a.flags & kFlagFeedback, "feedback");
  add(a.flags & kFlagTimeout, "timeout");
  add(a.flags & kFlagStop, "stop");
  if (flags.empty()) flags = "none";
  char line[256];
  std::snprintf(line, sizeof line,
                "cycle=%u t=%.6f team=%s id=%u vf=%.3f vl=%.3f va=%.3f kick=%s dribbler=%.2f "
                "charge=%d flags=%s\n",
                c.seq, static_cast<double>(c.t_ns - t0_ns) * 1e-9, c.yellow ? "yellow" : "blue",
                static_cast<unsigned>(a.id), static_cast<double>(velocity_from_air(a.vx)),
                static_cast<double>(velocity_from_air(a.vy)),
                static_cast<double>(angular_from_air(a.omega)), kick,
                static_cast<double>(dribbler_from_air(a.dribbler)), a.charge ? 1 : 0, flags.c_str());
  return line;
}

TextTransport::TextTransport(std::unique_ptr<sslkit::ByteSink> sink) : sink_(std::move(sink)) {}
TextTransport::~TextTransport() = default;

void TextTransport::send(const Cycle& c) {
  if (!have_t0_) {
    have_t0_ = true;
    t0_ = c.t_ns;
  }
  std::string out;
  for (std::size_t i = 0; i < c.count; ++i) out += format_record(c, c.robots[i], t0_);
  sink_->write(out);
  sink_->flush();  // a dry run is watched live
}

void TextTransport::finish() { sink_->commit(); }

std::string TextTransport::describe() const { return sink_->name(); }

// ---- serial base station -----------------------------------------------------------------

void feedback_to_proto(const Feedback& fb, sslkit::RobotFeedback& out) {
  out.Clear();
  out.set_id(fb.id);
  out.set_team(fb.yellow ? ::YELLOW : ::BLUE);
  out.set_battery(battery_from_air(fb.battery));
  out.set_capacitor(capacitor_from_air(fb.capacitor));
  out.set_ball_in_barrier(fb.ball_in_barrier);
  out.set_kicker_ready(fb.kicker_ready);
  for (std::int16_t w : fb.wheel) out.add_wheel_speeds(wheel_speed_from_air(w));
  out.set_error_flags(fb.errors);
  out.set_last_seq(fb.last_seq);
  out.set_dribbler_ball_contact(fb.ball_contact);
}

SerialTransport::SerialTransport(std::unique_ptr<sslkit::SerialPort> port)
    : port_(std::move(port)), fd_(port_->fd()), name_(port_->name()) {}

SerialTransport::SerialTransport(int fd, std::string name)
    : SerialTransport(std::make_unique<sslkit::SerialPort>(fd, name, 115200)) {}

SerialTransport::~SerialTransport() = default;

std::size_t SerialTransport::frame_cycle(const Cycle& c, std::uint8_t* out, std::size_t cap) {
  std::uint8_t frames[kMaxPacketsPerCycle][kCommandFrameSize];
  const std::size_t packets = encode_cycle(c, frames);
  std::size_t n = 0;
  for (std::size_t p = 0; p < packets; ++p) {
    // "0x00 F1 0x00 0x00 F2 0x00 ...": the empty frame between two delimiters is ignored.
    const std::size_t k = serial_frame(frames[p], kCommandFrameSize, out + n, cap - n);
    if (k == 0) return 0;
    n += k;
  }
  return n;
}

void SerialTransport::send(const Cycle& c) {
  std::uint8_t buf[kMaxPacketsPerCycle * kSerialFrameMax];
  const std::size_t n = frame_cycle(c, buf, sizeof buf);
  std::size_t off = 0;
  while (off < n) {
    const ssize_t w = ::write(fd_, buf + off, n - off);
    if (w > 0) {
      off += static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      // The link is not draining (base station stalled): drop the rest of this cycle rather
      // than block the sender; a half-written frame is ended by the next frame's leading 0x00.
      ++tx_dropped_;
      return;
    }
    throw Error(std::string("cannot write to the base station: ") + std::strerror(errno), name_);
  }
}

void SerialTransport::receive(std::vector<sslkit::RobotFeedback>& out) {
  std::uint8_t buf[512];
  for (;;) {
    const ssize_t r = ::read(fd_, buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;  // nothing more now
    // 0 is "no data" on a raw tty (VMIN = VTIME = 0) unless the line hung up (device
    // unplugged, pty closed), which poll() reports as POLLHUP and read() sometimes as EIO: an
    // error, not a reason to spin on a descriptor that stays readable.
    bool hangup = r < 0 && errno == EIO;
    if (r == 0) {
      pollfd p{fd_, POLLIN, 0};
      hangup = ::poll(&p, 1, 0) > 0 && (p.revents & POLLHUP);
      if (!hangup) return;
    }
    if (hangup)
      throw Error("the base station closed the serial link (hang-up)", name_);
    if (r < 0) throw Error(std::string("cannot read from the base station: ") + std::strerror(errno), name_);
    for (ssize_t i = 0; i < r; ++i) {
      const auto ev = rx_.push(buf[i]);
      if (ev == CobsReceiver::Event::Error) {
        ++rx_errors_;
        continue;
      }
      if (ev != CobsReceiver::Event::Frame) continue;
      Feedback fb;
      if (decode_feedback(rx_.data(), rx_.size(), fb) != Status::Ok) {
        ++rx_errors_;
        continue;
      }
      feedback_to_proto(fb, out.emplace_back());
    }
  }
}

}  // namespace sslkit::radio
