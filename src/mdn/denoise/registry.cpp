#include "mdn/denoise/registry.hpp"

#include <stdexcept>

namespace mdn {

void MethodRegistry::add(MethodInfo info) {
  for (auto& m : methods_)
    if (m.name == info.name) {
      m = std::move(info);
      return;
    }
  methods_.push_back(std::move(info));
}

const MethodInfo* MethodRegistry::find(const std::string& name) const {
  for (const auto& m : methods_)
    if (m.name == name) return &m;
  return nullptr;
}

std::unique_ptr<Denoiser> MethodRegistry::make(const MethodSpec& spec, const MethodContext& ctx) const {
  const MethodInfo* m = find(spec.name);
  if (!m) {
    std::string known;
    for (const auto& k : methods_) known += (known.empty() ? "" : ", ") + k.name;
    throw std::invalid_argument("unknown method '" + spec.name + "' (known: " + known + ")");
  }
  std::vector<std::string> keys;
  for (const auto& [k, v] : m->parameters) keys.push_back(k);
  spec.only(keys);
  return m->make(spec, ctx);
}

MethodRegistry& method_registry() {
  static MethodRegistry r = [] {
    MethodRegistry reg;
    register_classical_methods(reg);
    return reg;
  }();
  return r;
}

}  // namespace mdn
