// mdn --version: the program's version, then each model in the models folder and each one the
// methods need, with what identifies it: its sidecar's kind and format version, its size, its
// CRC-32, and the methods of this build that use it.
#include <fmt/format.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "commands.hpp"
#include "mdn/util/install_paths.hpp"

namespace mdn::cli {

namespace {

unsigned long crc32_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> buf(1 << 20);
  uLong crc = crc32(0L, Z_NULL, 0);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(buf.data()), static_cast<uInt>(in.gcount()));
  }
  return crc;
}

}  // namespace

std::string version_text(const MethodRegistry& registry) {
  namespace fs = std::filesystem;
  std::string s = fmt::format("mdn {}\nmodels in {}:\n", version(), registry.models_dir());
  std::map<std::string, std::vector<std::string>> users;  // model file -> methods
  for (const auto& m : registry.all()) {
    if (!m.shipped_model.empty()) users[m.shipped_model].push_back(m.name);
    for (const auto& f : m.other_models) users[f].push_back(m.name);
  }
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(registry.models_dir(), ec))
    if (e.path().extension() == ".pt") users[e.path().filename().string()];
  for (const auto& [file, methods] : users) {
    const fs::path path = fs::path(registry.models_dir()) / file;
    if (!fs::is_regular_file(path, ec)) {
      s += fmt::format("  {:<18} absent ({})\n", file, fmt::join(methods, ", "));
      continue;
    }
    std::string kind = "?", format = "?";
    fs::path sidecar = path;
    sidecar.replace_extension(".json");
    if (std::ifstream j(sidecar); j) {
      const auto doc = nlohmann::json::parse(j, nullptr, false);
      if (doc.is_object()) {
        kind = doc.value("kind", std::string("?"));
        if (doc.contains("format_version")) format = doc["format_version"].dump();
      }
    }
    s += fmt::format("  {:<18} {} format {}, {:.1f} MB, crc32 {:08x} ({})\n", file, kind, format, fs::file_size(path) / 1e6,
                     crc32_of(path.string()), methods.empty() ? std::string("no method's default: give it with --prior or --model") : fmt::format("{}", fmt::join(methods, ", ")));
  }
  const fs::path detector = fs::path(registry.models_dir()) / "contact-detector.json";
  if (fs::is_regular_file(detector, ec))
    s += fmt::format("  {:<18} mdn-contact-net, {:.1f} MB, crc32 {:08x} (foot contacts on noisy clips: --keep-contacts, foot metrics)\n",
                     detector.filename().string(), fs::file_size(detector) / 1e6, crc32_of(detector.string()));
  s.pop_back();
  return s;
}

}  // namespace mdn::cli
