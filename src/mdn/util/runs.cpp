#include "mdn/util/runs.hpp"

#include <algorithm>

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

void drop_short_runs(std::vector<std::uint8_t>& v, int n) {
  const int T = static_cast<int>(v.size());
  for (int f = 0; f < T;) {
    if (v[f]) {
      ++f;
      continue;
    }
    int e = f;
    while (e < T && !v[e]) ++e;
    if (f > 0 && e < T && e - f < n) std::fill(v.begin() + f, v.begin() + e, 1);
    f = e;
  }
  for (const auto& [b, e] : runs_of(v))
    if (e - b < n) std::fill(v.begin() + b, v.begin() + e, 0);
}

}  // namespace mdn
