// Priors and trained denoisers through a registry's model cache (denoise/model_cache.hpp), so that
// a grid search or a batch of clips loads each file once per registry. Paths resolve to the
// shipped model of the store's models folder when empty.
#pragma once

#include <memory>
#include <string>

#include "mdn/denoise/registry.hpp"
#include "mdn/nn/agnostic_model.hpp"
#include "mdn/nn/denoiser_model.hpp"
#include "mdn/nn/prior.hpp"

namespace mdn {

/// The prior at `path`, or the shipped CMU prior `models_dir/cmu_prior.pt` when `path` is empty.
std::shared_ptr<const Prior> shared_prior(const std::string& path, const ModelStore& store);
std::shared_ptr<const DenoiserModel> shared_denoiser(const std::string& path, const ModelStore& store);
std::shared_ptr<const AgnosticModel> shared_agnostic(const std::string& path, const ModelStore& store);

}  // namespace mdn
