// Method specifications as the command line writes them: "name" or "name:key=value:key=value"
// (e.g. "gaussian:sigma=2", "savgol:window=15:order=3"). Parsing keeps the keys in order and
// reports unknown keys and bad numbers as std::invalid_argument naming the method.
// Public header (include/mdn/mdn.hpp).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace mdn {

struct MethodSpec {
  std::string name;
  std::vector<std::pair<std::string, std::string>> params;

  static MethodSpec parse(const std::string& text);
  std::string text() const;
  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  int integer(const std::string& key, int fallback) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  /// Throws when a key outside `allowed` is present.
  void only(const std::vector<std::string>& allowed) const;
};

/// Splits "a,b:x=1,c" on commas.
std::vector<std::string> split_methods(const std::string& list);

}  // namespace mdn
