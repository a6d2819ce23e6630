// Facts about a clip that several commands need: which joints move, whether frame 0 is the
// reference T-pose that cgspeed's converter inserts, and per-joint rotation ranges.
//
// The cgspeed reference pose is recognised from the source channel values: in frame 0 the root's
// rotation channels are exactly zero while in frame 1 they are not (a captured frame never has an
// exactly zero root orientation on all three axes), and every rotation channel of frame 0 lies
// within 15 degrees of zero (a rest pose). Motions without BVH source values never match.
#pragma once

#include <vector>

#include "mdn/core/motion.hpp"

namespace mdn {

bool has_reference_tpose(const Motion& m);

/// Joints whose local rotation moves by more than `tolerance_rad` (geodesic, from the first
/// frame) in frames [begin, end), or whose translation moves by more than 1e-6 of the rest height.
std::vector<int> animated_joints(const Motion& m, int begin = 0, int end = -1, double tolerance_rad = 1e-3);

}  // namespace mdn
