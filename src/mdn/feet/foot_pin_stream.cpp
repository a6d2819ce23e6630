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
  push_points(foot_point_positions_mm(frame, rig_).row(0));
}

void FootPinStream::push_input(const Keypoints& frame) {
  if (frame.num_frames() != 1) throw std::invalid_argument("FootPinStream: push one frame at a time");
  if (frame.dims() != 3) throw std::invalid_argument("FootPinStream: keypoints must be 3D");
  if (!keypoints_started_) {
    bool legs_seen = !rig_.empty();
    for (const Leg& l : rig_.legs)
      for (int p : {l.hip, l.knee, l.ankle}) legs_seen = legs_seen && keypoint_at(frame, 0, p).allFinite();
    if (!legs_seen) return void(++lead_);
    keypoints_started_ = true;
    up_ = find_up_axis(frame, rig_);
    keypoint_unit_mm_ = keypoint_unit_mm(frame, rig_);
    foot_of_leg_ = feet_of_legs(frame.layout(), rig_);
    last_seen_ = Eigen::RowVectorXd::Constant(3 * static_cast<Eigen::Index>(rig_.points.size()), std::nan(""));
    for (size_t k = 0; k < rig_.points.size(); ++k)
      last_seen_.segment<3>(3 * k) = keypoint_at(frame, 0, rig_.legs[rig_.points[k].leg].ankle).transpose() * keypoint_unit_mm_;
  }
  Eigen::RowVectorXd p = foot_point_positions(frame, rig_).row(0) * keypoint_unit_mm_;
  for (Eigen::Index k = 0; k < p.size() / 3; ++k) {
    if (p.segment<3>(3 * k).allFinite()) last_seen_.segment<3>(3 * k) = p.segment<3>(3 * k);
    else p.segment<3>(3 * k) = last_seen_.segment<3>(3 * k);
  }
  push_points(p);
}

void FootPinStream::push_points(const Eigen::RowVectorXd& mm) {
  inputs_.push_back(mm);
  ++pushed_;
  const long keep_from = std::min(pinned_, pushed_ - window_);  // the window, and every frame not yet pinned
  while (pushed_ - static_cast<long>(inputs_.size()) < keep_from) inputs_.pop_front();
}

void FootPinStream::decide(const Eigen::RowVectorXd& now_all, double unit, std::vector<double>& w, std::vector<Vec3>& pins) {
  if (pinned_ >= pushed_) throw std::logic_error("FootPinStream: a frame pinned before its input was pushed");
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
  const bool window_long_enough = pushed_ - window_begin_ >= min_window_;
  w.resize(points_.size());
  pins.resize(points_.size());
  for (size_t k = 0; k < points_.size(); ++k) {
    Point& p = points_[k];
    const auto& decided = window_contacts_.on[k];
    const Vec3 now = now_all.segment<3>(3 * k).transpose();
    const bool decided_on = decided[at] && window_long_enough;
    if (!decided_on) p.released = false;
    else if (on_[k] && (now - p.pin).norm() * unit > lock_radius_mm_) p.released = true;  // dragged: it moves
    const bool on = decided_on && !p.released && now.allFinite();
    decided_[k] = decided_on;
    if (on && !on_[k]) {
      p.sum = now + smoothstep(p.level) * (p.pin - now);  // where the point is shown
      p.n = 1;
      p.pin = p.sum;
    } else if (on && p.level < 1) {
      p.sum += now;
      p.pin = p.sum / ++p.n;
    }
    // The contact ends within the frames already decided after this one; a foot still easing on
    // rises through those tentative ends.
    bool ending = false;
    if (p.eased_on)
      for (long j = at + 1; j < static_cast<long>(decided.size()); ++j) ending = ending || !decided[j];
    on_[k] = on;
    p.level = std::clamp(p.level + (on && !ending ? 1.0 : -1.0) / (blend_ + 1), 0.0, 1.0);
    p.eased_on = on && (p.eased_on || p.level >= 1);
    w[k] = smoothstep(p.level);
    pins[k] = p.pin;
  }
  ++pinned_;
}

Motion FootPinStream::pin(Motion est) {
  if (rig_.empty()) return ++pinned_, est;
  const double unit = est.skeleton().unit_mm() > 0 ? est.skeleton().unit_mm() : 1.0;
  const Eigen::RowVectorXd pos = foot_point_positions_mm(est, rig_).row(0) / unit;
  std::vector<double> w;
  std::vector<Vec3> pins;
  decide(pos, unit, w, pins);
  const KneeEase ease;
  pin_legs(est, 0, rig_, w, pins, pos, nullptr, &ease);
  return est;
}

Keypoints FootPinStream::pin(Keypoints est) {
  if (lead_pinned_ < lead_) return ++lead_pinned_, est;
  if (rig_.empty()) return ++pinned_, est;
  const Eigen::RowVectorXd pos = foot_point_positions(est, rig_).row(0);
  std::vector<double> w;
  std::vector<Vec3> pins;
  decide(pos, keypoint_unit_mm_, w, pins);
  const KneeEase ease;
  pin_keypoint_legs(est, 0, rig_, foot_of_leg_, w, pins, pos, nullptr, &ease);
  return est;
}

namespace {

// A whole clip through a FootPinStream: frame f pinned once the input is pushed up to f + lookahead.
template <class Clip, class Put>
Clip stream_pins(const Clip& estimate, const Clip& input, const FootRig& rig, int lookahead, FootContacts* contacts, Put put) {
  const int T = estimate.num_frames();
  if (input.num_frames() != T) throw std::invalid_argument("keep_contacts_streaming: the estimate and the input have different frames");
  FootPinStream stream(rig, estimate.fps());
  Clip out = estimate;
  if (contacts) {
    *contacts = FootContacts();
    contacts->frames = T;
    contacts->on.assign(rig.points.size(), std::vector<std::uint8_t>(T, 0));
  }
  int pushed = 0;
  for (int f = 0; f < T; ++f) {
    for (; pushed < std::min(T, f + lookahead + 1); ++pushed) stream.push_input(input.slice(pushed, pushed + 1));
    put(out, f, stream.pin(estimate.slice(f, f + 1)));
    if (contacts)
      for (size_t k = 0; k < rig.points.size(); ++k) contacts->on[k][f] = stream.last_contacts()[k];
  }
  return out;
}

}  // namespace

Motion keep_contacts_streaming(const Motion& estimate, const Motion& input, const FootRig& rig, int lookahead, FootContacts* contacts) {
  return stream_pins(estimate, input, rig, lookahead, contacts, [](Motion& out, int f, const Motion& one) {
    for (int j = 0; j < out.num_joints(); ++j) out.rotation(f, j) = one.rotation(0, j);
  });
}

Keypoints keep_contacts_streaming(const Keypoints& estimate, const Keypoints& input, const FootRig& rig, int lookahead, FootContacts* contacts) {
  return stream_pins(estimate, input, rig, lookahead, contacts, [](Keypoints& out, int f, const Keypoints& one) {
    std::copy(one.data(), one.data() + static_cast<size_t>(one.num_points()) * one.dims(), out.point(f, 0));
  });
}

}  // namespace mdn
