#include "vision/camera_clock.hpp"

#include <algorithm>
#include <cmath>

#include "vision/detection.hpp"

namespace sslkit::vision {

CameraClock::CameraClock(CameraClockParams p) : p_(p) {
  p_.window = std::clamp(p_.window, 10, kMaxWindow);
}

void CameraClock::restart(const CameraFrame& f) {
  n_ = head_ = 0;
  sx_ = sy_ = sxx_ = sxy_ = 0;
  base_frame_ = f.frame_number;
  base_t_ = f.t_capture;
  dirty_ = true;
}

std::uint32_t CameraClock::observe(const CameraFrame& f) {
  ++frames_;
  std::uint32_t missed = 0;
  if (!started_) {
    started_ = true;
    restart(f);
  } else if (f.frame_number <= last_frame_ || f.frame_number - last_frame_ > p_.reset_gap) {
    // A restarted vision or a long outage: the old line says nothing about the new one.
    if (f.frame_number != last_frame_) {
      ++resets_;
      restart(f);
    } else {
      return 0;  // a duplicate frame number carries no timing information
    }
  } else {
    missed = f.frame_number - last_frame_ - 1;
    missed_ += missed;
  }
  last_frame_ = f.frame_number;

  if (f.frame_number - base_frame_ > 50000) rebase(f.frame_number, f.t_capture);
  const double x = static_cast<double>(f.frame_number - base_frame_);
  const double y = f.t_capture - base_t_;
  if (n_ == p_.window) {  // slide: remove the oldest sample
    const double ox = fx_[head_], oy = ft_[head_];
    sx_ -= ox, sy_ -= oy, sxx_ -= ox * ox, sxy_ -= ox * oy;
  } else {
    ++n_;
  }
  fx_[head_] = x, ft_[head_] = y;
  sx_ += x, sy_ += y, sxx_ += x * x, sxy_ += x * y;
  head_ = (head_ + 1) % p_.window;
  dirty_ = true;

  if (f.t_capture_camera) {
    const double off = f.t_capture - *f.t_capture_camera;
    // Exponential mean: the offset drifts slowly; alpha chosen for ~100 frames.
    cam_offset_ = cam_n_ == 0 ? off : cam_offset_ + (off - cam_offset_) * 0.01;
    ++cam_n_;
  }
  if (f.t_receive > 0) {
    const double off = f.t_receive - f.t_capture;
    // The minimum delay is the transport floor; let it creep up slowly so a clock
    // step of the vision PC is followed within a few seconds.
    if (recv_n_ == 0 || off < recv_offset_) recv_offset_ = off;
    else recv_offset_ += 1e-5;
    ++recv_n_;
  }
  return missed;
}

// Moves the origin of the regression near the newest sample, so the sums of
// squares keep their precision over hours of frames.
void CameraClock::rebase(std::uint32_t frame, double t) {
  const double dx = static_cast<double>(frame - base_frame_);
  const double dy = t - base_t_;
  base_frame_ = frame;
  base_t_ = t;
  sx_ = sy_ = sxx_ = sxy_ = 0;
  for (int i = 0; i < n_; ++i) {
    fx_[i] -= dx, ft_[i] -= dy;
    sx_ += fx_[i], sy_ += ft_[i], sxx_ += fx_[i] * fx_[i], sxy_ += fx_[i] * ft_[i];
  }
  dirty_ = true;
}

void CameraClock::refit() const {
  if (!dirty_) return;
  dirty_ = false;
  slope_ = icept_ = jitter_ = 0;
  if (n_ < 2) return;
  const double n = n_;
  const double den = n * sxx_ - sx_ * sx_;
  if (!(std::abs(den) > 1e-12)) return;
  slope_ = (n * sxy_ - sx_ * sy_) / den;
  icept_ = (sy_ - slope_ * sx_) / n;
  double ss = 0;
  for (int i = 0; i < n_; ++i) {
    const double r = ft_[i] - (icept_ + slope_ * fx_[i]);
    ss += r * r;
  }
  jitter_ = std::sqrt(ss / n);
}

double CameraClock::frame_interval() const {
  if (!ready()) return 0;
  refit();
  return (slope_ >= p_.min_interval && slope_ <= p_.max_interval) ? slope_ : 0.0;
}

double CameraClock::frame_rate() const {
  const double i = frame_interval();
  return i > 0 ? 1.0 / i : 0.0;
}

double CameraClock::jitter() const {
  if (!ready()) return 0;
  refit();
  return jitter_;
}

double CameraClock::corrected_time(const CameraFrame& f, TimeSource src) const {
  switch (src) {
    case TimeSource::kCapture:
      return f.t_capture;
    case TimeSource::kRegression: {
      if (!ready() || frame_interval() <= 0 || f.frame_number < base_frame_) return f.t_capture;
      const double t = base_t_ + icept_ + slope_ * static_cast<double>(f.frame_number - base_frame_);
      // Never move a frame by more than a few jitters: a real delay must survive.
      const double lim = std::max(4 * jitter_, 1e-4);
      return std::clamp(t, f.t_capture - lim, f.t_capture + lim);
    }
    case TimeSource::kCameraClock:
      if (f.t_capture_camera && cam_n_ > 0) return *f.t_capture_camera + cam_offset_;
      return f.t_capture;
  }
  return f.t_capture;
}

}  // namespace sslkit::vision
