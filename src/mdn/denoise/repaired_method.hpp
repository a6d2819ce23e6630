// A method behind the outlier repair of denoise/outlier_repair.hpp: what the registry makes of a
// method string with "repair=1" (or of a method that repairs by default, without "repair=0").
//
// Contract. A body-pose track is repaired (held frames, rotation spikes) and then given to the
// inner method; other tracks (root, keypoints) go to it as they are. A repairing method does not
// stream: the repair reads frames up to a second ahead. `active = false` only renames the inner
// method (a method that repairs by default, asked not to), streams included.
#pragma once

#include <memory>
#include <string>

#include "mdn/denoise/method.hpp"

namespace mdn {

std::unique_ptr<const Method> with_outlier_repair(std::unique_ptr<const Method> inner, std::string name, bool active);

}  // namespace mdn
