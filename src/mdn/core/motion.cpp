#include "mdn/core/motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mdn {

namespace {
const std::shared_ptr<const Skeleton>& empty_skeleton() {
  static const auto s = std::make_shared<const Skeleton>();
  return s;
}
}  // namespace

Motion::Motion() : skeleton_(empty_skeleton()) {}

Motion::Motion(Skeleton skeleton, double fps, int num_frames)
    : Motion(std::make_shared<const Skeleton>(std::move(skeleton)), fps, num_frames) {}

Motion::Motion(std::shared_ptr<const Skeleton> skeleton, double fps, int num_frames)
    : skeleton_(skeleton ? std::move(skeleton) : empty_skeleton()), fps_(check_fps(fps)), num_frames_(num_frames) {
  if (num_frames < 0) throw std::invalid_argument("negative frame count");
  const size_t n = static_cast<size_t>(num_frames) * skeleton_->num_joints();
  rotations_.assign(n, Quat::Identity());
  translations_.resize(n);
  for (int f = 0; f < num_frames; ++f)
    for (int j = 0; j < num_joints(); ++j) translation(f, j) = skeleton_->joint(j).offset;
}

void Motion::set_fps(double fps) { fps_ = check_fps(fps); }

ClipDescription Motion::description() const {
  ClipDescription d;
  d.kind = ClipKind::Rotations;
  d.fps = fps_;
  d.skeleton = skeleton_;
  return d;
}

void Motion::set_source(std::shared_ptr<const ClipSource> src, std::vector<int> rows) {
  if (src && static_cast<int>(rows.size()) != num_frames_) throw std::logic_error("source rows do not match frames");
  source_row_ = src ? std::move(rows) : std::vector<int>{};
  source_ = std::move(src);
}

void Motion::drop_source() {
  source_.reset();
  source_row_.clear();
}

Motion Motion::slice(int begin, int end) const {
  if (begin < 0 || end > num_frames_ || begin > end) throw std::out_of_range("slice outside the motion");
  Motion out(skeleton_, fps_, 0);
  out.num_frames_ = end - begin;
  const size_t J = num_joints();
  out.rotations_.assign(rotations_.begin() + begin * J, rotations_.begin() + end * J);
  out.translations_.assign(translations_.begin() + begin * J, translations_.begin() + end * J);
  if (source_) {
    out.source_ = source_;
    out.source_row_.assign(source_row_.begin() + begin, source_row_.begin() + end);
  }
  return out;
}

Motion Motion::decimate(int begin, int step) const {
  if (step < 1 || begin < 0) throw std::invalid_argument("bad decimation");
  Motion out(skeleton_, fps_ / step, 0);
  const size_t J = num_joints();
  std::vector<int> rows;
  for (int f = begin; f < num_frames_; f += step) {
    out.rotations_.insert(out.rotations_.end(), rotations_.begin() + f * J, rotations_.begin() + (f + 1) * J);
    out.translations_.insert(out.translations_.end(), translations_.begin() + f * J, translations_.begin() + (f + 1) * J);
    if (source_) rows.push_back(source_row_[f]);
    ++out.num_frames_;
  }
  if (source_) out.set_source(source_, std::move(rows));
  return out;
}

Motion resample(const Motion& m, double fps) {
  check_fps(fps, "target frame rate");
  const double ratio = m.fps() / fps;
  const double rounded = std::round(ratio);
  if (rounded >= 1 && same_fps(ratio, rounded)) {
    Motion out = m.decimate(0, static_cast<int>(rounded));
    out.set_fps(fps);
    return out;
  }
  const int n = m.num_frames() == 0 ? 0 : static_cast<int>(std::floor((m.num_frames() - 1) / ratio + 1e-9)) + 1;
  return sample_frames(m, 0.0, ratio, n, fps);
}

Motion sample_frames(const Motion& m, double first, double step, int n, double fps) {
  check_fps(fps, "target frame rate");
  Motion out(m.shared_skeleton(), fps, m.num_frames() == 0 ? 0 : n);
  const int last = m.num_frames() - 1;
  for (int i = 0; i < out.num_frames(); ++i) {
    const double t = std::clamp(first + i * step, 0.0, static_cast<double>(last));
    const int f0 = std::min(static_cast<int>(std::floor(t)), last);
    const int f1 = std::min(f0 + 1, last);
    const double w = t - f0;
    for (int j = 0; j < m.num_joints(); ++j) {
      out.rotation(i, j) = slerp(m.rotation(f0, j), m.rotation(f1, j), w);
      out.translation(i, j) = (1 - w) * m.translation(f0, j) + w * m.translation(f1, j);
    }
  }
  return out;
}

}  // namespace mdn
