// Outlier repair of a body-pose track before a method smooths it: frames a tracker held (dropped
// frames) and single-frame rotation spikes are rebuilt from the frames around them, so that a
// smoother does not spread them over their neighbours. Public header (include/mdn/mdn.hpp).
//
// Contract. The track is a body pose (continuous axis-angle, 3 columns per joint, radians) at
// `fps`. In order:
//  1. Held frames: a run of frames each equal to the one before it (every column within
//     kHeldTolerance: captured motion never repeats a pose, and a file may write one rotation in
//     two ways, such as 174.915 and -185.085 degrees) that ends within one second and before
//     the track's last frame is a tracker that held its last good pose. Each column of the run is
//     rebuilt by a cubic Hermite curve from the last good frame to the next one, with the
//     velocities measured just outside the run. Longer runs and runs that reach the last frame
//     are kept: the motion may really stop there.
//  2. Spikes, per joint: r(t), the rotation that takes the halfway rotation of an inner frame's
//     two neighbours to its own, and d(t) its angle, against the joint's own scale m, the median
//     of d over the track. A frame where d is a local maximum above max(kSpikeRatio * m,
//     kSpikeFloor), and where both neighbours' r point back against its own by more than
//     kSpikeEcho times its angle (a spike pulls their halfway rotations its way, to about half;
//     a burst of real acceleration bends them the same way; a stop, or a hold that ends, leaves
//     them straight; next to an end frame, which has no r, the other neighbour alone), is
//     replaced by that halfway rotation, as the axis-angle nearest the previous frame's; passes
//     repeat, at most kSpikePasses, until none is found. The first and last frames are kept:
//     from one side a spike cannot be told from a turn.
// Gaussian noise has a median d near its own size, so at sigma up to 0.2 rad nothing is found.
// Clean motion's d is its angular acceleration: on the shared clips at 30 fps all three tests
// pass on 1 joint-frame in 20,000 (CMU: the data's own one-frame flips, fast kicks) and 1 in
// 48,000 (Bandai), where the repair rounds a peak off. Floor, ratio and the neighbour test were
// chosen on the validation tables (docs/models.md, "Outlier repair"). Spikes under the floor and
// two-frame plateaus are left to the method.
// Tracks shorter than 4 frames are returned unchanged.
#pragma once

#include "mdn/filters/track.hpp"

namespace mdn {

constexpr double kHeldTolerance = 1e-9;  // radians
constexpr double kSpikeRatio = 8.0;
constexpr double kSpikeFloor = 0.3;  // radians
constexpr double kSpikeEcho = 0.25;
constexpr int kSpikePasses = 3;

struct OutlierRepairCount {
  int held_frames = 0;
  int spikes = 0;  // joint-frames
};

OutlierRepairCount repair_pose_outliers(Track& pose, double fps);

}  // namespace mdn
