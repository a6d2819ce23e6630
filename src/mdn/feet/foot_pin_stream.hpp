// `--keep-contacts` for frames as they arrive (`mdn stream`, denoise/motion_stream.hpp): each foot
// is pinned while it touches the ground, from contacts decided on the input without a later frame
// than the caller has.
//
// Contract. `push_input` takes the input's frames in order (one-frame motions of the rig's
// skeleton); `pin` takes the estimate of the oldest input frame not yet pinned, which must have
// been pushed, and returns it with its feet pinned. Contacts: for each frame pinned, detect_contacts
// (feet/contacts.hpp: the learned detector on a noisy input, else the thresholds) over the last
// `window_s` seconds of input up to the newest frame pushed (longer where the frame to pin lies
// further back), read at that frame: a frame's contact is decided with the later frames pushed by
// then (a stream's lookahead) and never changes. No contact is decided while the window holds less
// than `min_window_s` seconds (a stream's first frames: a floor read on a few frames finds every
// foot on it). Per foot point, a level rises by 1 / (blend + 1) per frame in contact and falls by
// as much otherwise, and already while a frame decided after it is out of contact (blend =
// `blend_s` x fps frames; the level within [0, 1]; a point still easing on, whose level has not
// reached 1 since its contact started, keeps rising while frames decided after it are out of
// contact: the newest frames' decisions, made with the least future, are tentative); the point's weight is its smoothstep, so the
// foot eases onto its pin inside a contact and off it around its end, with no jump. The pin is
// where the point is shown when the contact starts (the estimate, or its pinned position while a
// release still eases), then the mean of that and the estimate's positions while the level rises,
// then fixed. A point whose estimate lies more than `lock_radius_mm` from its pin is let go
// (eased off as at a contact's end) until its contact ends: a foot that far from where the method
// puts it moves, whatever the detection says. The legs are then pinned by the IK of
// feet/leg_ik.hpp with its KneeEase (the knee angle blended by the weight, a soft IK near full
// extension), since a stream cannot smooth the knee over later frames as keep_contacts does. The
// up axis is the first input frame's (feet/foot_rig.hpp). State is bounded by the window.
// 3D keypoints (a rig of the layout, feet/foot_rig.hpp) stream alike through the keypoint
// overloads, one-frame tracks: the knee and ankle points move where the IK puts them and the
// foot's points with the foot (feet/leg_ik.hpp's pin_keypoint_legs). Their up axis and unit
// (keypoint_unit_mm) are those of the first frame whose legs' hip, knee and ankle are all seen;
// frames before it are handed back as they are. A foot point missing from an input frame is
// taken where it was last seen (a toe not seen yet: at its ankle), and a point whose estimate is
// missing is not held on that frame. One stream serves one kind of clip.
// `keep_contacts_streaming` runs a whole clip through it as a stream of that lookahead would
// (the streaming evaluation). Choices measured on the validation splits: docs/feet.md.
#pragma once

#include <deque>
#include <vector>

#include <Eigen/Core>

#include "mdn/feet/contacts.hpp"

namespace mdn {

class FootPinStream {
 public:
  FootPinStream(FootRig rig, double fps, ContactOptions options = {}, double window_s = 2.0, double blend_s = 0.15,
                double min_window_s = 0.5, double lock_radius_mm = 120);
  void push_input(const Motion& frame);
  Motion pin(Motion estimate);
  void push_input(const Keypoints& frame);
  Keypoints pin(Keypoints estimate);
  /// Per foot point: decided in contact on the frame last pinned (held or let go by the radius).
  const std::vector<std::uint8_t>& last_contacts() const { return decided_; }

 private:
  struct Point {
    double level = 0;
    Vec3 pin = Vec3::Zero();  // file units
    Vec3 sum = Vec3::Zero();  // of the positions the pin is the mean of
    int n = 0;
    bool released = false;  // let go before the contact's decided end
    bool eased_on = false;  // fully on its pin since the contact started
  };
  FootRig rig_;
  double fps_;
  ContactOptions options_;
  int window_, blend_;
  long min_window_;
  double lock_radius_mm_;
  std::vector<int> point_leg_;
  UpAxis up_;
  std::deque<Eigen::RowVectorXd> inputs_;  // foot point positions (mm) of the window's frames
  long pushed_ = 0, pinned_ = 0, detected_at_ = -1, window_begin_ = 0;
  FootContacts window_contacts_;
  std::vector<Point> points_;
  std::vector<std::uint8_t> on_;       // held (decided and not let go)
  std::vector<std::uint8_t> decided_;
  // Keypoints: frames pushed and pinned before the first with whole legs, the track's unit, the
  // foot points last seen (mm), the points each leg's foot carries.
  long lead_ = 0, lead_pinned_ = 0;
  bool keypoints_started_ = false;
  double keypoint_unit_mm_ = 1;
  Eigen::RowVectorXd last_seen_;
  std::vector<std::vector<int>> foot_of_leg_;

  void push_points(const Eigen::RowVectorXd& mm);
  /// The next frame to pin: each point's weight and pin (file units), its estimate at `now` (file units).
  void decide(const Eigen::RowVectorXd& now, double unit, std::vector<double>& weight, std::vector<Vec3>& pins);
};

/// `estimate` pinned frame by frame by a FootPinStream that has been pushed `input`'s frames up to
/// f + lookahead when frame f is pinned; with `contacts`, the contacts it decided.
Motion keep_contacts_streaming(const Motion& estimate, const Motion& input, const FootRig& rig, int lookahead,
                               FootContacts* contacts = nullptr);
Keypoints keep_contacts_streaming(const Keypoints& estimate, const Keypoints& input, const FootRig& rig, int lookahead,
                                  FootContacts* contacts = nullptr);

}  // namespace mdn
