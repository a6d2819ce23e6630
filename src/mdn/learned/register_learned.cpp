#include "mdn/learned/register_learned.hpp"

namespace mdn {

void register_learned_methods(MethodRegistry& r) {
  register_latent_methods(r);
  register_neural_methods(r);
}

MethodRegistry standard_registry(const std::string& models_dir) {
  MethodRegistry r(models_dir);
  register_classical_methods(r);
  register_learned_methods(r);
  return r;
}

}  // namespace mdn
