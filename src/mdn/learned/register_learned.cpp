#include "mdn/learned/register_learned.hpp"

namespace mdn {

void register_learned_methods(MethodRegistry& r) {
  register_latent_methods(r);
  register_neural_methods(r);
}

}  // namespace mdn
