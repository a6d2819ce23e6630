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

}  // namespace mdn
