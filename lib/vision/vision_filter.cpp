#include "vision/vision_filter.hpp"

#include <algorithm>

#include "ssl_vision_wrapper.pb.h"

namespace sslkit::vision {

VisionFilter::VisionFilter(const VisionParams& p)
    : p_(p), buffer_(p_.buffer), robots_(p_.robots), ball_(p_.ball, p_.model, cams_) {
  clocks_.resize(CameraPositions::kMaxCameras);
  last_heard_.fill(-1e300);
}

const CameraClock* VisionFilter::clock(std::uint32_t camera) const {
  return camera < clocks_.size() ? clocks_[camera].get() : nullptr;
}

void VisionFilter::set_geometry(const SSL_GeometryData& g) {
  ++stats_.geometry;
  cams_.update(g);
  if (g.has_field()) field_ = Field::from_geometry(g.field());
  if (p_.model_from_geometry && g.has_models()) p_.model = BallParams::from_geometry(g.models(), p_.model);
}

int VisionFilter::push(const SSL_WrapperPacket& w, double t_receive) {
  ++stats_.packets;
  if (w.has_geometry()) set_geometry(w.geometry());
  if (!w.has_detection()) return 0;
  CameraFrame f;
  if (!frame_from_proto(w.detection(), t_receive, &f, &stats_.conversion)) {
    ++stats_.bad_frames;
    return 0;
  }
  return push_frame(std::move(f));
}

int VisionFilter::push_frame(CameraFrame f) {
  if (f.camera >= CameraPositions::kMaxCameras || !std::isfinite(f.t_capture)) {
    ++stats_.bad_frames;
    return 0;
  }
  auto& clk = clocks_[f.camera];
  if (!clk) clk = std::make_unique<CameraClock>(p_.clock);
  stats_.missed_frames += clk->observe(f);
  f.t = clk->corrected_time(f, p_.time_source);
  buffer_.push(std::move(f));
  int n = 0;
  CameraFrame out;
  while (buffer_.pop(&out)) process(out), ++n;
  return n;
}

int VisionFilter::flush() {
  int n = 0;
  CameraFrame out;
  while (buffer_.pop_any(&out)) process(out), ++n;
  return n;
}

void VisionFilter::process(const CameraFrame& f) {
  ++stats_.frames;
  newest_ = std::max(newest_, f.t);
  last_heard_[f.camera] = std::max(last_heard_[f.camera], f.t);
  robots_.process(f);
  robots_.published_at(f.t, &pub_);
  ball_.process(f, pub_);
}

const Snapshot& VisionFilter::snapshot(double t) {
  snap_.t = t;
  snap_.t_capture_latest = newest_;
  ++snap_.frame;
  snap_.robots.clear();
  for (const auto& r : robots_.fuse(t))
    if (r.published) snap_.robots.push_back(r);
  ball_.state(t, snap_.robots, &snap_.ball);
  snap_.cameras.clear();
  for (std::uint32_t c = 0; c < CameraPositions::kMaxCameras; ++c)
    if (newest_ - last_heard_[c] <= p_.camera_timeout) snap_.cameras.push_back(c);
  return snap_;
}

std::optional<double> VisionFilter::capture_time_of(double t_local) const {
  // The camera with the newest data defines the mapping.
  const CameraClock* best = nullptr;
  double bt = -1e300;
  for (std::uint32_t c = 0; c < CameraPositions::kMaxCameras; ++c)
    if (clocks_[c] && clocks_[c]->has_receive_offset() && last_heard_[c] > bt) best = clocks_[c].get(), bt = last_heard_[c];
  if (!best) return std::nullopt;
  return t_local - best->receive_offset();
}

}  // namespace sslkit::vision
