// Runs of a per-frame flag: the [begin, end) spans where it is set, in order.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace mdn {

std::vector<std::pair<int, int>> runs_of(const std::vector<std::uint8_t>& flags);

}  // namespace mdn
