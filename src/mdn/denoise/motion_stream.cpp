#include "mdn/denoise/motion_stream.hpp"

#include <stdexcept>

#include "mdn/core/motion_analysis.hpp"
#include "mdn/core/rotation.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/denoise/clip_denoise.hpp"
#include "mdn/feet/foot_pin_stream.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/reference_pose.hpp"

namespace mdn {

namespace {

// Frames [begin, end) of `frames` as one motion, their sources' rows stacked (what the offline
// reader's source holds for those frames).
Motion stacked(const std::vector<Motion>& frames, size_t begin, size_t end) {
  const auto& sk = frames.front().shared_skeleton();
  Motion m(sk, frames.front().fps(), static_cast<int>(end - begin));
  std::shared_ptr<ClipSource> src;
  const auto* first = frames[begin].source().get();
  if (first && first->values.rows() == 1) {
    src = std::make_shared<ClipSource>();
    src->format = first->format;
    src->values.resize(static_cast<Eigen::Index>(end - begin), first->values.cols());
  }
  std::vector<int> rows;
  for (size_t i = begin; i < end; ++i) {
    const int f = static_cast<int>(i - begin);
    for (int j = 0; j < m.num_joints(); ++j) {
      m.rotation(f, j) = frames[i].rotation(0, j);
      m.translation(f, j) = frames[i].translation(0, j);
    }
    const auto* s = frames[i].source().get();
    if (src && s && s->format == src->format && s->values.rows() == 1 && s->values.cols() == src->values.cols())
      src->values.row(f) = s->values.row(0);
    else
      src.reset();
    rows.push_back(f);
  }
  if (src) m.set_source(src, rows);
  return m;
}

}  // namespace

MotionStream::MotionStream(const Method& method, std::shared_ptr<const Skeleton> skeleton, double fps, std::vector<std::string> joint_names,
                           bool keep_root, std::string name)
    : method_(method), skeleton_(std::move(skeleton)), fps_(fps), names_(std::move(joint_names)), keep_root_(keep_root), name_(std::move(name)) {
  method_.require_stream(fps_, name_);
}

MotionStream::~MotionStream() = default;

void MotionStream::keep_contacts(const std::vector<std::string>& ankles) {
  if (started_ || !first_.empty()) throw std::logic_error("MotionStream::keep_contacts after the first push");
  pins_ = std::make_unique<FootPinStream>(legs_to_pin(*skeleton_, ankles, name_), fps_);
}

void MotionStream::push(const Motion& frame, std::vector<Motion>& ready) {
  if (started_) return feed(frame, ready);
  first_.push_back(frame);
  if (first_.size() == 2) tpose_ = has_reference_tpose(stacked(first_, 0, 2));
  if (first_.size() == 2 && tpose_) return;  // the take starts at frame 1: wait for its second frame
  if (first_.size() >= 2) start(ready);
}

void MotionStream::start(std::vector<Motion>& ready) {
  const bool tpose = tpose_;  // decided at frame 1 (a stream of one frame has none)
  const size_t begin = tpose ? 1 : 0;
  started_ = true;
  if (begin >= first_.size()) {  // the reference T-pose alone
    ready.push_back(first_.front());
    first_.clear();
    return;
  }
  const Motion take = stacked(first_, begin, first_.size());
  method_.requirements().require(take.description(), name_);
  root_ = motion_root(take);
  const Skeleton& sk = *skeleton_;
  if (!names_.empty() || !method_.requirements().joints.empty()) {
    joints_ = select_joints(method_, take, names_, name_);
  } else {
    joints_ = candidate_body_joints(sk, root_);
    filter_moving_only_ = candidates_need_motion(sk);
    if (joints_.empty()) throw InputError(name_, "no joint below the root has three rotation channels: nothing to denoise");
  }
  moved_.assign(joints_.size(), 0);
  previous_axis_angle_.assign(joints_.size(), Vec3::Zero());
  reference_ = take.slice(0, 1);
  for (Channel c : sk.joint(root_).channels) root_position_ = root_position_ || !is_rotation(c);
  TrackInfo info;
  info.kind = TrackKind::BodyPose;
  info.fps = fps_;
  info.skeleton = skeleton_;
  info.joints = joints_;
  info.name = name_;
  body_ = method_.open_stream(info, 3 * static_cast<int>(joints_.size()));
  if (!keep_root_ && method_.requirements().any_channels) {
    info.kind = TrackKind::RootPosition;
    position_ = method_.open_stream(info, 3);
    info.kind = TrackKind::RootOrientation;
    orientation_ = method_.open_stream(info, 4);
  }
  if (tpose) ready.push_back(first_.front());
  std::vector<Motion> frames = std::move(first_);
  first_.clear();
  for (size_t i = begin; i < frames.size(); ++i) feed(frames[i], ready);
}

void MotionStream::feed(const Motion& frame, std::vector<Motion>& ready) {
  const size_t K = joints_.size();
  std::vector<double> row(3 * K), body(3 * K);
  for (size_t k = 0; k < K; ++k) {
    const Quat& q = frame.rotation(0, joints_[k]);
    const Vec3 v = fed_ == 0 ? quat_to_axis_angle(q) : axis_angle_near(q, previous_axis_angle_[k]);
    previous_axis_angle_[k] = v;
    for (int c = 0; c < 3; ++c) row[3 * k + c] = v[c];
    if (filter_moving_only_ && !moved_[k]) moved_[k] = joint_moved(frame, 0, reference_, 0, joints_[k]);
  }
  waiting_.push_back(frame);
  if (pins_) pins_->push_input(frame);
  const bool got = body_->push(row.data(), body.data());
  double position[3], orientation[4];
  if (position_) {
    const Vec3 t = frame.translation(0, root_);
    const Quat q = same_hemisphere(frame.rotation(0, root_), fed_ == 0 ? frame.rotation(0, root_) : previous_orientation_);
    previous_orientation_ = q;
    const double p_in[3] = {t.x(), t.y(), t.z()}, q_in[4] = {q.w(), q.x(), q.y(), q.z()};
    if (position_->push(p_in, position) != got || orientation_->push(q_in, orientation) != got)
      throw std::logic_error(method_.name() + ": the root's streams and the body's hand out frames at different times");
  }
  ++fed_;
  if (got) emit(body, position, orientation, ready);
}

void MotionStream::emit(const std::vector<double>& body, const double* position, const double* orientation, std::vector<Motion>& ready) {
  Motion out = std::move(waiting_.front());
  waiting_.pop_front();
  for (size_t k = 0; k < joints_.size(); ++k)
    if (!filter_moving_only_ || moved_[k]) out.rotation(0, joints_[k]) = axis_angle_to_quat(Vec3(body[3 * k], body[3 * k + 1], body[3 * k + 2]));
  if (position_) {
    if (root_position_) out.translation(0, root_) = Vec3(position[0], position[1], position[2]);
    const Quat q(orientation[0], orientation[1], orientation[2], orientation[3]);
    if (q.norm() > 1e-12) out.rotation(0, root_) = q.normalized();
  }
  if (pins_) out = pins_->pin(std::move(out));
  ready.push_back(std::move(out));
}

void MotionStream::flush(std::vector<Motion>& ready) {
  if (flushed_) return;
  flushed_ = true;
  if (!started_) {
    if (first_.empty()) return;
    start(ready);
  }
  if (!body_) return;
  std::vector<double> body(3 * joints_.size());
  double position[3], orientation[4];
  while (body_->flush(body.data())) {
    if (position_ && (!position_->flush(position) || !orientation_->flush(orientation)))
      throw std::logic_error(method_.name() + ": the root's streams hold fewer frames than the body's");
    emit(body, position, orientation, ready);
  }
}

}  // namespace mdn
