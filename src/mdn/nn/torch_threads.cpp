#include "mdn/nn/torch_threads.hpp"

#include <torch/torch.h>

#include <dlfcn.h>

#include <cstdlib>

namespace mdn {

void set_torch_threads(int threads) {
  if (threads < 1) threads = 1;
  setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
  torch::set_num_threads(threads);
  // OpenBLAS (the pthread build) keeps its own pool, which LibTorch's setting does not reach.
  using SetThreads = void (*)(int);
  if (auto f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(threads);
  static bool interop_set = false;
  if (!interop_set) {
    interop_set = true;
    try {
      torch::set_num_interop_threads(1);
    } catch (const c10::Error&) {
      // already started: LibTorch allows setting it only once, before any inter-op work
    }
  }
}

}  // namespace mdn
