// BVH reader on arbitrary bytes, with small limits so that the fuzzer explores structure, not size.
#include <string_view>

#include "mdn/io/bvh.hpp"
#include "mdn/io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  mdn::BvhReadOptions o;
  o.limits.max_joints = 512;
  o.limits.max_frames = 4096;
  o.limits.max_values = 1 << 22;
  try {
    const mdn::Motion m = mdn::parse_bvh(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bvh", o);
    (void)m.num_frames();
  } catch (const mdn::InputError&) {
  }
  return 0;
}
