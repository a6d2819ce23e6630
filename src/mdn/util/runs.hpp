// Runs of a per-frame flag: the [begin, end) spans where it is set, in order, and the cleaning of
// short runs and gaps.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace mdn {

std::vector<std::pair<int, int>> runs_of(const std::vector<std::uint8_t>& flags);

/// Closes the gaps shorter than n frames between runs (not those at either end), then drops the
/// runs shorter than n frames.
void drop_short_runs(std::vector<std::uint8_t>& flags, int n);

}  // namespace mdn
