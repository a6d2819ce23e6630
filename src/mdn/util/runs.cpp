#include "mdn/util/runs.hpp"

namespace mdn {

std::vector<std::pair<int, int>> runs_of(const std::vector<std::uint8_t>& v) {
  std::vector<std::pair<int, int>> runs;
  const int n = static_cast<int>(v.size());
  for (int f = 0; f < n;) {
    if (!v[f]) {
      ++f;
      continue;
    }
    int e = f;
    while (e < n && v[e]) ++e;
    runs.emplace_back(f, e);
    f = e;
  }
  return runs;
}

}  // namespace mdn
