#include "mdn/denoise/rotation_stream.hpp"

#include <cmath>

#include "mdn/io/input_error.hpp"

namespace mdn {

RotationStream::RotationStream(const Method& method, std::shared_ptr<const Skeleton> skeleton, double fps, std::string name)
    : method_(method), skeleton_(std::move(skeleton)), fps_(fps), name_(std::move(name)) {
  reset();
}

void RotationStream::reset() {
  stream_ = std::make_unique<MotionStream>(method_, skeleton_, fps_, std::vector<std::string>{}, false, name_);
  ready_.clear();
  pushed_ = handed_ = 0;
  flushed_ = false;
}

bool RotationStream::push(const double* in, double* out) {
  const int J = skeleton_->num_joints();
  Motion frame(skeleton_, fps_, 1);
  for (int j = 0; j < J; ++j) {
    const Quat q(in[4 * j], in[4 * j + 1], in[4 * j + 2], in[4 * j + 3]);
    if (!q.coeffs().allFinite() || q.norm() < 1e-9)
      throw InputError(name_, "frame " + std::to_string(pushed_) + ", joint '" + skeleton_->joint(j).name + "': not a rotation (a zero or non-finite quaternion)");
    frame.rotation(0, j) = q.normalized();
  }
  ++pushed_;
  stream_->push(frame, batch_);
  for (auto& m : batch_) ready_.push_back(std::move(m));
  batch_.clear();
  return hand_out(out, false);
}

bool RotationStream::flush(double* out) {
  if (!flushed_) {
    flushed_ = true;
    stream_->flush(batch_);
    for (auto& m : batch_) ready_.push_back(std::move(m));
    batch_.clear();
  }
  return hand_out(out, true);
}

bool RotationStream::hand_out(double* out, bool all) {
  if (ready_.empty() || (!all && pushed_ - handed_ <= lookahead())) return false;
  const Motion& m = ready_.front();
  for (int j = 0; j < skeleton_->num_joints(); ++j) {
    const Quat& q = m.rotation(0, j);
    out[4 * j] = q.w(), out[4 * j + 1] = q.x(), out[4 * j + 2] = q.y(), out[4 * j + 3] = q.z();
  }
  ready_.pop_front();
  ++handed_;
  return true;
}

}  // namespace mdn
