// Shared, cached loading of priors and models, so that a grid search or a batch of clips loads
// each file once. Paths resolve to the shipped model when empty.
#pragma once

#include <memory>
#include <string>

#include "mdn/nn/prior.hpp"

namespace mdn {

/// The prior at `path`, or the shipped CMU prior `models_dir/cmu_prior.pt` when `path` is empty.
std::shared_ptr<const Prior> shared_prior(const std::string& path, const std::string& models_dir);

}  // namespace mdn
