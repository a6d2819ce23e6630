// The method registry the bindings (the C API, the Python module) hand their callers: every
// method this build has (the learned ones where it links LibTorch) with the models of
// `models_dir`, or the shipped ones (util/install_paths.hpp) when it is empty.
#pragma once

#include <string>

#include "mdn/denoise/registry.hpp"
#include "mdn/util/install_paths.hpp"
#ifdef MDN_WITH_TORCH
#include "mdn/learned/register_learned.hpp"
#endif

namespace mdn::bindings {

inline MethodRegistry make_registry(const std::string& models_dir) {
  const std::string dir = models_dir.empty() ? default_models_dir() : models_dir;
#ifdef MDN_WITH_TORCH
  return standard_registry(dir);
#else
  MethodRegistry r(dir);
  register_classical_methods(r);
  return r;
#endif
}

}  // namespace mdn::bindings
