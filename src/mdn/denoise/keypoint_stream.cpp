#include "mdn/denoise/keypoint_stream.hpp"

#include <algorithm>

#include "mdn/core/clip_description.hpp"
#include "mdn/feet/foot_pin_stream.hpp"

namespace mdn {

KeypointStream::KeypointStream(const Method& method, std::shared_ptr<const KeypointLayout> layout, double fps, std::string name, bool keep_contacts)
    : method_(method), layout_(std::move(layout)), fps_(fps), name_(std::move(name)), frame_(layout_, fps_, 1) {
  method_.require_stream(fps_, name_);
  ClipDescription desc;
  desc.kind = ClipKind::Keypoints;
  desc.fps = fps_;
  desc.layout = layout_;
  method_.requirements().require(desc, name_);
  if (keep_contacts) rig_ = keypoint_legs_to_pin(*layout_, name_);  // 3D with legs, or the InputError
  reset();
}

KeypointStream::~KeypointStream() = default;

void KeypointStream::reset() {
  TrackInfo info;
  info.kind = TrackKind::Coordinates;
  info.fps = fps_;
  info.layout = layout_;
  info.name = name_;
  stream_ = method_.open_stream(info, channels());
  if (!rig_.empty()) pins_ = std::make_unique<FootPinStream>(rig_, fps_);
}

void KeypointStream::pin(double* out) {
  if (!pins_) return;
  std::copy(out, out + channels(), frame_.data());
  const Keypoints held = pins_->pin(frame_);
  std::copy(held.data(), held.data() + channels(), out);
}

bool KeypointStream::push(const double* in, double* out) {
  if (pins_) {
    std::copy(in, in + channels(), frame_.data());
    pins_->push_input(frame_);
  }
  if (!stream_->push(in, out)) return false;
  pin(out);
  return true;
}

bool KeypointStream::flush(double* out) {
  if (!stream_->flush(out)) return false;
  pin(out);
  return true;
}

}  // namespace mdn
