// Registers the learned methods (latent methods over the prior, neural denoisers) with the
// method registry. Called once by the mdn command when it is built with LibTorch.
#pragma once

#include "mdn/denoise/registry.hpp"

namespace mdn {

void register_latent_methods(MethodRegistry& r);
void register_neural_methods(MethodRegistry& r);
void register_learned_methods(MethodRegistry& r);

}  // namespace mdn
