// ModelCache: trained models and priors loaded once per holder, so that a grid search or a batch
// of clips reads each file once. Each MethodRegistry owns one; nothing is cached process-wide.
// Public header (include/mdn/mdn.hpp).
//
// Contract. `get<T>(path, load)` returns the object `load()` made for (T, path) the first time it
// was asked for, from then on the same shared object. Thread-safe; a load that throws leaves
// nothing behind, so the next call tries again.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <typeindex>
#include <utility>

namespace mdn {

class ModelCache {
 public:
  template <class T, class Load>
  std::shared_ptr<const T> get(const std::string& path, Load&& load) {
    std::lock_guard<std::mutex> lock(mu_);
    const auto key = std::make_pair(std::type_index(typeid(T)), path);
    auto it = items_.find(key);
    if (it != items_.end()) return std::static_pointer_cast<const T>(it->second);
    auto made = std::make_shared<const T>(load());
    items_.emplace(key, made);
    return made;
  }
  size_t size() const {
    std::lock_guard<std::mutex> lock(mu_);
    return items_.size();
  }

 private:
  mutable std::mutex mu_;
  std::map<std::pair<std::type_index, std::string>, std::shared_ptr<const void>> items_;
};

}  // namespace mdn
