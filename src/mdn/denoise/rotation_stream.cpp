#include "mdn/denoise/rotation_stream.hpp"

#include "mdn/denoise/pose_arrays.hpp"

namespace mdn {

RotationStream::RotationStream(const Method& method, std::shared_ptr<const Skeleton> skeleton, double fps, std::string name,
                               PoseStreamOptions options)
    : method_(method), skeleton_(std::move(skeleton)), fps_(fps), name_(std::move(name)), options_(std::move(options)) {
  reset();
}

void RotationStream::reset() {
  stream_ = std::make_unique<MotionStream>(method_, skeleton_, fps_, std::vector<std::string>{}, options_.keep_root, name_);
  if (options_.keep_contacts) stream_->keep_contacts(options_.ankles);
  ready_.clear();
  pushed_ = handed_ = 0;
  flushed_ = false;
}

bool RotationStream::push(const double* in, double* out) {
  Motion frame(skeleton_, fps_, 1);
  read_pose(frame, 0, in, options_.translations ? in + 4 * skeleton_->num_joints() : nullptr, name_, pushed_);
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
  write_pose(ready_.front(), 0, out, options_.translations ? out + 4 * skeleton_->num_joints() : nullptr);
  ready_.pop_front();
  ++handed_;
  return true;
}

}  // namespace mdn
