#include "mdn/denoise/registry.hpp"

#include <filesystem>
#include <stdexcept>

#include "mdn/denoise/repaired_method.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

MethodRegistry::MethodRegistry(std::string models_dir) : models_dir_(std::move(models_dir)), cache_(std::make_shared<ModelCache>()) {}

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

std::unique_ptr<const Method> MethodRegistry::make(const MethodSpec& spec, const MethodContext& ctx) const {
  const MethodInfo* m = find(spec.name);
  try {
    if (!m) {
      std::string known;
      for (const auto& k : methods_) known += (known.empty() ? "" : ", ") + k.name;
      throw std::invalid_argument("unknown method '" + spec.name + "' (known: " + known + ")");
    }
    std::vector<std::string> keys{"repair"};
    for (const auto& [k, v] : m->parameters) keys.push_back(k);
    spec.only(keys);
    if (!spec.has("repair") && !m->repairs_outliers) return m->make(spec, ctx, ModelStore{models_dir_, *cache_});
    const int repair = spec.integer("repair", m->repairs_outliers ? 1 : 0);
    if (repair != 0 && repair != 1) throw std::invalid_argument("method '" + spec.name + "': repair must be 0 or 1");
    MethodSpec inner_spec{spec.name, {}};
    for (const auto& kv : spec.params)
      if (kv.first != "repair") inner_spec.params.push_back(kv);
    auto inner = m->make(inner_spec, ctx, ModelStore{models_dir_, *cache_});
    std::string name = inner->name();
    if ((repair == 1) != m->repairs_outliers) name += ":repair=" + std::to_string(repair);
    return with_outlier_repair(std::move(inner), std::move(name), repair == 1);
  } catch (const std::invalid_argument& e) {
    throw InputError("--method", e.what());
  }
}

std::unique_ptr<const Method> MethodRegistry::make(const std::string& spec, const MethodContext& ctx) const {
  MethodSpec s;
  try {
    s = MethodSpec::parse(spec);
  } catch (const std::invalid_argument& e) {
    throw InputError("--method", e.what());
  }
  return make(s, ctx);
}

bool MethodRegistry::available(const std::string& name) const {
  const MethodInfo* m = find(name);
  if (!m) return false;
  std::error_code ec;
  return m->shipped_model.empty() || std::filesystem::exists(models_dir_ + "/" + m->shipped_model, ec);
}

std::string MethodRegistry::default_method() const { return available("mdn-denoiser") ? "mdn-denoiser" : "laplacian"; }

}  // namespace mdn
