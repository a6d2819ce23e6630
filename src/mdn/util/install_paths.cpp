#include "mdn/util/install_paths.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#ifndef MDN_VERSION
#define MDN_VERSION "unknown"
#endif
#ifndef MDN_SOURCE_MODELS
#define MDN_SOURCE_MODELS ""
#endif

namespace mdn {

namespace fs = std::filesystem;

const char* version() { return MDN_VERSION; }

std::string installed_data_dir(const std::string& what) {
  Dl_info info{};
  if (!dladdr(reinterpret_cast<void*>(&installed_data_dir), &info) || !info.dli_fname) return {};
  std::error_code ec;
  fs::path dir = fs::weakly_canonical(fs::path(info.dli_fname), ec).parent_path();
  if (ec) return {};
  for (int up = 0; up <= 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
    const fs::path candidate = dir / "share" / "mdn" / what;
    if (fs::is_directory(candidate, ec)) return candidate.string();
    if (dir == dir.root_path()) break;
  }
  return {};
}

std::string default_models_dir() {
  if (const char* env = std::getenv("MDN_MODELS"); env && *env) return env;
  const std::string installed = installed_data_dir("models");
  return installed.empty() ? std::string(MDN_SOURCE_MODELS) : installed;
}

}  // namespace mdn
