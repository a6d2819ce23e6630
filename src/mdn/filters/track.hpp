// A track: frames x channels of real values sampled at a constant rate, each channel filtered
// independently. Every filter here maps a track to a track of the same shape.
#pragma once

#include <Eigen/Core>

namespace mdn {

using Track = Eigen::MatrixXd;

}  // namespace mdn
