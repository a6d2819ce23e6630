// Registers the learned methods (latent methods over the prior, neural denoisers) with a method
// registry, and makes the standard registry (classical and learned methods) in one call.
#pragma once

#include "mdn/denoise/registry.hpp"

namespace mdn {

void register_latent_methods(MethodRegistry& r);
void register_neural_methods(MethodRegistry& r);
void register_learned_methods(MethodRegistry& r);
/// Every method, classical and learned, with the shipped models of `models_dir`. Sets LibTorch
/// (and OpenBLAS) to one thread, as the mdn command runs, so that every caller gets the command's
/// numbers bit for bit; `set_torch_threads` (nn/torch_threads.hpp) changes it afterwards.
MethodRegistry standard_registry(const std::string& models_dir);

}  // namespace mdn
