// Whether frame 0 of a clip is the reference T-pose that cgspeed's BVH converter inserts (the CMU
// files of ../shared/data/cmu; PROTOCOL.md drops it).
//
// Contract. Recognised from the BVH source channel values: in frame 0 the root's rotation channels
// are exactly zero while in frame 1 they are not (a captured frame never has an exactly zero root
// orientation on all three axes), and every rotation channel of frame 0 lies within 15 degrees of
// zero (a rest pose). Motions without BVH source values never match.
#pragma once

#include "mdn/core/motion.hpp"

namespace mdn {

bool has_reference_tpose(const Motion& m);

/// The frames of a cgspeed file that come before the take: the reference T-pose and the
/// converter's blend from it into the first captured pose, which turns every joint by up to 0.5
/// rad per frame at 120 fps over raw frames 1 to 5 and settles by frame 8 (measured on the shared
/// CMU clips). 1 + 8 frames at 120 fps (1 + round(fps / 15) at another rate); 0 for any other
/// clip. Not motion: the dataset drops them (data/dataset.hpp).
int frames_before_take(const Motion& m);

}  // namespace mdn
