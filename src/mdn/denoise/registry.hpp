// The registry of denoising methods: a name, a one-line description, its parameters with
// defaults, a validation grid (the candidates `mdn eval` tries on the validation split when a
// method is named without parameters), and a factory. Public header (include/mdn/mdn.hpp).
//
// Contract. A registry is an object its caller holds (the CLI keeps one; a test may hold two):
// it knows the folder of the shipped models and owns the cache of the models its methods load,
// so that two registries with different folders in one process each get their own models.
// Classical methods register with `register_classical_methods` (libmdn); learned ones with
// `register_learned_methods` (libmdn_torch), so that a build without LibTorch still has every
// filter. `make` turns a method string ("gaussian:sigma=2", denoise/method_spec.hpp) into a
// configured method; an unknown name, an unknown parameter or a bad value is an InputError
// naming `--method`. Every method takes one more key, "repair" (0 or 1): its body poses first go
// through the outlier repair of denoise/outlier_repair.hpp (denoise/repaired_method.hpp); the
// learned offline denoisers do so by default (`repairs_outliers`), and the key appears in a
// method's name only where it differs from that default.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mdn/denoise/method.hpp"
#include "mdn/denoise/method_spec.hpp"
#include "mdn/denoise/model_cache.hpp"

namespace mdn {

/// What the caller chooses for one method besides its string: model files (--prior, --model).
struct MethodContext {
  std::string prior;  // VAE prior for latent methods (empty: the shipped one)
  std::string model;  // trained denoiser for "neural"
  int threads = 1;
};

/// What a factory is given by the registry: the shipped models' folder and the model cache.
struct ModelStore {
  std::string models_dir;
  ModelCache& cache;
};

struct MethodInfo {
  std::string name;
  std::string family;  // "reference", "classical", "latent", "neural"
  std::string description;
  std::vector<std::pair<std::string, std::string>> parameters;  // key, default
  std::vector<std::string> grid;  // parameter sets ("sigma=1", ...) tried on validation; empty: defaults only
  std::function<std::unique_ptr<Method>(const MethodSpec&, const MethodContext&, const ModelStore&)> make;
  /// The shipped model file the method needs (relative to the models folder); empty: none.
  std::string shipped_model;
  /// Further shipped files it uses for some parameters (mdn-stream's larger lookaheads).
  std::vector<std::string> other_models = {};
  /// Whether the method's body poses go through the outlier repair (denoise/outlier_repair.hpp)
  /// unless its string says "repair=0"; any other method takes "repair=1".
  bool repairs_outliers = false;
};

class MethodRegistry {
 public:
  explicit MethodRegistry(std::string models_dir = {});
  const std::string& models_dir() const { return models_dir_; }
  ModelCache& cache() const { return *cache_; }

  void add(MethodInfo info);
  const MethodInfo* find(const std::string& name) const;
  const std::vector<MethodInfo>& all() const { return methods_; }
  std::unique_ptr<const Method> make(const MethodSpec& spec, const MethodContext& ctx = {}) const;
  std::unique_ptr<const Method> make(const std::string& spec, const MethodContext& ctx = {}) const;
  /// Whether the method is registered and its shipped model (if any) is in the models folder.
  bool available(const std::string& name) const;
  /// The best shipped method available (a learned one when its model is present, else the best
  /// classical filter).
  std::string default_method() const;

 private:
  std::string models_dir_;
  std::vector<MethodInfo> methods_;
  std::shared_ptr<ModelCache> cache_;
};

void register_classical_methods(MethodRegistry& r);

}  // namespace mdn
