#include "mdn/learned/prior_cache.hpp"

namespace mdn {

std::shared_ptr<const Prior> shared_prior(const std::string& path, const ModelStore& store) {
  const std::string p = path.empty() ? store.models_dir + "/cmu_prior.pt" : path;
  return store.cache.get<Prior>(p, [&] { return Prior::load(p); });
}

std::shared_ptr<const DenoiserModel> shared_denoiser(const std::string& path, const ModelStore& store) {
  return store.cache.get<DenoiserModel>(path, [&] { return DenoiserModel::load(path); });
}

std::shared_ptr<const AgnosticModel> shared_agnostic(const std::string& path, const ModelStore& store) {
  return store.cache.get<AgnosticModel>(path, [&] { return AgnosticModel::load(path); });
}

}  // namespace mdn
