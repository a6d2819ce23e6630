// Foot contacts: which foot points touch the ground, frame by frame, from their heights and speeds.
//
// Contract. `positions` is frames x (3 * points) in mm (feet/foot_rig.hpp). Each coordinate is
// first smoothed by a Gaussian (filters/gaussian_filter.hpp) of `smooth_s` seconds on a noisy
// clip (the white-noise level of its coordinates, the median absolute third difference /
// (0.6745 sqrt 20), above `noisy_jitter_mm`) and of `clean_smooth_s` on a clean one: enough to
// read a noisy clip, and little enough on a clean one that a running foot's short stance is not
// blurred into the swing around it. A point's floor is the `floor_quantile` of its smoothed height
// over the clip (its height when it stands on the ground: an ankle stands higher than a toe tip);
// the ground is the lowest floor. A point is in contact on frame f when its smoothed height is
// within `height_mm` of its floor and its speed (3D, central differences smoothed by the same
// Gaussian) is below `speed_mm_s`. Runs shorter than `min_run_s` are dropped and gaps shorter than
// it closed. Smoothing shrinks each run by about the kernel's width, so its edges are then moved
// back: on a clean clip outwards, up to 3 sigma, while the raw point is low and slow by the same
// test, which puts an abrupt plant's edges on its frames; on a noisy clip by 2/3 sigma. Defaults
// were chosen on the validation splits (docs/feet.md).
// Where the legs of the points are known and a learned detector is at hand (`net`, else the
// shipped one: feet/contact_net.hpp), it decides each frame instead of the thresholds on a noisy
// clip and on a drifting one (no point slower than `still_speed_mm_s`, by differences over
// 1/15 s, on a tenth of its frames: a clean clip always has a foot that stands, and a drift's
// white-noise level is that of a clean clip), on the positions resampled linearly to its rate and
// read back at the nearest of its frames, its runs and gaps shorter than `min_run_s` cleaned as
// the thresholds' are; `learned = false` keeps the thresholds. The floors are the rule's either
// way, smoothed as on a noisy clip where the detector decides.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "mdn/feet/contact_net.hpp"
#include "mdn/feet/foot_rig.hpp"

namespace mdn {

struct ContactOptions {
  double smooth_s = 0.15;        // on a noisy clip
  double clean_smooth_s = 0.03;  // on a clean one
  double height_mm = 80;
  double speed_mm_s = 400;
  double min_run_s = 0.1;
  double floor_quantile = 0.05;
  double noisy_jitter_mm = 10;    // white-noise level above which a clip counts as noisy
  double still_speed_mm_s = 150;  // no point slower than this on a tenth of the frames: a drift, for the detector
  bool learned = true;
  const ContactNet* net = nullptr;  // nullptr: shipped_contact_net()
};

struct FootContacts {
  UpAxis up;
  int frames = 0;
  double ground_mm = 0;
  std::vector<double> floor_mm;                // per point
  std::vector<std::vector<std::uint8_t>> on;  // per point, per frame: 1 in contact
  int points() const { return static_cast<int>(on.size()); }
  bool any(int f) const;                       // some point in contact on frame f
};

/// `min_run_s` in frames at `fps` (at least 1): the shortest run, and gap, that contacts keep.
int min_run_frames(const ContactOptions& options, double fps);

/// `point_leg`: the leg of each point (FootPoint::leg); empty, the thresholds decide.
FootContacts detect_contacts(const Eigen::MatrixXd& positions, double fps, UpAxis up, const ContactOptions& options = {},
                             const std::vector<int>& point_leg = {});

/// The contacts of a motion's foot points (an empty result when the rig is empty).
FootContacts detect_contacts(const Motion& motion, const FootRig& rig, const ContactOptions& options = {});

/// The contacts of 3D keypoints' foot points (a rig of the layout; `unit_mm` millimetres per unit
/// of the track), their missing points filled by interpolation; an empty result for 2D or no legs.
FootContacts detect_contacts(const Keypoints& keypoints, const FootRig& rig, double unit_mm, const ContactOptions& options = {});

/// Runs [begin, end) of contact of point k.
std::vector<std::pair<int, int>> contact_runs(const FootContacts& c, int k);

/// Share of point-frames where `a` and `b` agree (same points and frames).
double contact_agreement(const FootContacts& a, const FootContacts& b);

/// Counts of an estimated detection against a reference one, poolable over clips.
struct ContactAgreement {
  long point_frames = 0, agree = 0, ref_on = 0, est_on = 0, both_on = 0;
  double agreement() const { return point_frames ? static_cast<double>(agree) / point_frames : 1.0; }
  double recall() const { return ref_on ? static_cast<double>(both_on) / ref_on : 1.0; }
  double precision() const { return est_on ? static_cast<double>(both_on) / est_on : 1.0; }
  double prevalence() const { return point_frames ? static_cast<double>(ref_on) / point_frames : 0.0; }
  void add(const ContactAgreement& o);
};
ContactAgreement compare_contacts(const FootContacts& estimate, const FootContacts& reference);

}  // namespace mdn
