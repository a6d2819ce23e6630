// Resource limits for readers. The defaults fit any real motion-capture file with room to spare;
// a file beyond them is refused with an InputError before memory is taken for it.
// Public header (include/mdn/mdn.hpp).
#pragma once

#include <cstdint>

namespace mdn {

struct ReadLimits {
  std::uint64_t max_file_bytes = 2ull << 30;      // 2 GiB of text or zip
  std::uint64_t max_member_bytes = 2ull << 30;    // one inflated npz member
  int max_joints = 10000;
  int max_channels = 60000;
  std::int64_t max_frames = 50'000'000;           // 4.8 days at 120 fps
  std::uint64_t max_values = 400'000'000;         // frames x channels (3.2 GB of doubles)
};

}  // namespace mdn
