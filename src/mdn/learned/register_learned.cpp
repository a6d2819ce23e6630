#include "mdn/learned/register_learned.hpp"

#include "mdn/nn/malloc_policy.hpp"
#include "mdn/nn/torch_threads.hpp"

namespace mdn {

void register_learned_methods(MethodRegistry& r) {
  register_latent_methods(r);
  register_neural_methods(r);
}

MethodRegistry standard_registry(const std::string& models_dir) {
  set_torch_threads(1);
  keep_freed_memory_for_reuse();
  MethodRegistry r(models_dir);
  register_classical_methods(r);
  register_learned_methods(r);
  return r;
}

}  // namespace mdn
