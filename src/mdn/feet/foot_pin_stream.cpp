#include "mdn/feet/foot_pin_stream.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mdn/feet/leg_ik.hpp"

namespace mdn {

FootPinStream::FootPinStream(FootRig rig, double fps, ContactOptions options, double window_s, double blend_s, double min_window_s,
                             double lock_radius_mm)
    : rig_(std::move(rig)), fps_(fps), options_(options), window_(std::max(2, static_cast<int>(std::lround(window_s * fps)))),
      blend_(std::max(1, static_cast<int>(std::lround(blend_s * fps)))), min_window_(std::max(1L, std::lround(min_window_s * fps))),
      lock_radius_mm_(lock_radius_mm) {
  for (const FootPoint& p : rig_.points) point_leg_.push_back(p.leg);
  points_.resize(rig_.points.size());
  on_.assign(rig_.points.size(), 0);
  decided_ = on_;
}

void FootPinStream::push_input(const Motion& frame) {
  if (frame.num_frames() != 1) throw std::invalid_argument("FootPinStream: push one frame at a time");
  if (pushed_ == 0) up_ = find_up_axis(frame, rig_);
  const Eigen::MatrixXd p = foot_point_positions_mm(frame, rig_);
  inputs_.push_back(p.row(0));
  ++pushed_;
  const long keep_from = std::min(pinned_, pushed_ - window_);  // the window, and every frame not yet pinned
  while (pushed_ - static_cast<long>(inputs_.size()) < keep_from) inputs_.pop_front();
}

Motion FootPinStream::pin(Motion est) {
  if (pinned_ >= pushed_) throw std::logic_error("FootPinStream: a frame pinned before its input was pushed");
  if (rig_.empty()) return ++pinned_, est;
  const long first = pushed_ - static_cast<long>(inputs_.size());
  if (detected_at_ != pushed_) {
    const long begin = std::max(first, std::min(pinned_, pushed_ - window_));
    Eigen::MatrixXd x(pushed_ - begin, inputs_.front().size());
    for (long f = begin; f < pushed_; ++f) x.row(f - begin) = inputs_[f - first];
    window_contacts_ = detect_contacts(x, fps_, up_, options_, point_leg_);
    window_begin_ = begin;
    detected_at_ = pushed_;
  }
  const long at = pinned_ - window_begin_;
  if (at < 0) throw std::logic_error("FootPinStream: the frame to pin has left the window");
  const Skeleton& s = est.skeleton();
  const double unit = s.unit_mm() > 0 ? s.unit_mm() : 1.0;
  const Eigen::MatrixXd pos = foot_point_positions_mm(est, rig_) / unit;
  const bool window_long_enough = pushed_ - window_begin_ >= min_window_;
  std::vector<double> w(points_.size());
  for (size_t k = 0; k < points_.size(); ++k) {
    Point& p = points_[k];
    const auto& decided = window_contacts_.on[k];
    const Vec3 now = pos.block<1, 3>(0, 3 * k).transpose();
    const bool decided_on = decided[at] && window_long_enough;
    if (!decided_on) p.released = false;
    else if (on_[k] && (now - p.pin).norm() * unit > lock_radius_mm_) p.released = true;  // dragged: it moves
    const bool on = decided_on && !p.released;
    decided_[k] = decided_on;
    if (on && !on_[k]) {
      p.sum = now + smoothstep(p.level) * (p.pin - now);  // where the point is shown
      p.n = 1;
      p.pin = p.sum;
    } else if (on && p.level < 1) {
      p.sum += now;
      p.pin = p.sum / ++p.n;
    }
    bool ending = false;  // the contact ends within the frames already decided after this one
    for (long j = at + 1; j < static_cast<long>(decided.size()); ++j) ending = ending || !decided[j];
    on_[k] = on;
    p.level = std::clamp(p.level + (on && !ending ? 1.0 : -1.0) / (blend_ + 1), 0.0, 1.0);
    w[k] = smoothstep(p.level);
  }
  std::vector<Vec3> pins(points_.size());
  for (size_t k = 0; k < points_.size(); ++k) pins[k] = points_[k].pin;
  const KneeEase ease;
  pin_legs(est, 0, rig_, w, pins, pos.row(0), nullptr, &ease);
  ++pinned_;
  return est;
}

Motion keep_contacts_streaming(const Motion& estimate, const Motion& input, const FootRig& rig, int lookahead, FootContacts* contacts) {
  const int T = estimate.num_frames();
  if (input.num_frames() != T) throw std::invalid_argument("keep_contacts_streaming: the estimate and the input have different frames");
  FootPinStream stream(rig, estimate.fps());
  Motion out = estimate;
  if (contacts) {
    *contacts = FootContacts();
    contacts->frames = T;
    contacts->on.assign(rig.points.size(), std::vector<std::uint8_t>(T, 0));
  }
  int pushed = 0;
  for (int f = 0; f < T; ++f) {
    for (; pushed < std::min(T, f + lookahead + 1); ++pushed) stream.push_input(input.slice(pushed, pushed + 1));
    const Motion one = stream.pin(estimate.slice(f, f + 1));
    for (int j = 0; j < out.num_joints(); ++j) out.rotation(f, j) = one.rotation(0, j);
    if (contacts)
      for (size_t k = 0; k < rig.points.size(); ++k) contacts->on[k][f] = stream.last_contacts()[k];
  }
  return out;
}

}  // namespace mdn
