// The registry of denoising methods: a name, a one-line description, its parameters with
// defaults, a validation grid (the candidates `mdn eval` tries on the validation split when a
// method is named without parameters), and a factory. Classical methods register here from
// libmdn; learned ones from libmdn_torch (`register_learned_methods`), so that a build without
// LibTorch still has every filter.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mdn/denoise/denoiser.hpp"
#include "mdn/denoise/method_spec.hpp"

namespace mdn {

/// What a factory may need besides the spec: model files.
struct MethodContext {
  std::string prior;     // --prior PATH
  std::string model;     // --model PATH (learned denoisers)
  std::string models_dir;  // where shipped models live
  int threads = 1;
};

struct MethodInfo {
  std::string name;
  std::string family;  // "reference", "classical", "latent", "neural"
  std::string description;
  std::vector<std::pair<std::string, std::string>> parameters;  // key, default
  std::vector<std::string> grid;  // parameter sets ("sigma=1", ...) tried on validation; empty: defaults only
  std::function<std::unique_ptr<Denoiser>(const MethodSpec&, const MethodContext&)> make;
};

class MethodRegistry {
 public:
  void add(MethodInfo info);
  const MethodInfo* find(const std::string& name) const;
  /// std::invalid_argument naming the method (and the known ones) when it is unknown.
  std::unique_ptr<Denoiser> make(const MethodSpec& spec, const MethodContext& ctx) const;
  const std::vector<MethodInfo>& all() const { return methods_; }

 private:
  std::vector<MethodInfo> methods_;
};

/// The process-wide registry with the classical methods registered.
MethodRegistry& method_registry();
void register_classical_methods(MethodRegistry& r);

}  // namespace mdn
