#include "mdn/learned/prior_cache.hpp"

#include <map>
#include <mutex>

namespace mdn {

std::shared_ptr<const Prior> shared_prior(const std::string& path, const std::string& models_dir) {
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<const Prior>> cache;
  const std::string p = path.empty() ? models_dir + "/cmu_prior.pt" : path;
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(p);
  if (it != cache.end()) return it->second;
  auto prior = std::make_shared<const Prior>(Prior::load(p));
  cache[p] = prior;
  return prior;
}

}  // namespace mdn
