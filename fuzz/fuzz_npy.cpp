// NPY parser on arbitrary bytes.
#include <string_view>

#include "mdn/io/input_error.hpp"
#include "mdn/io/npy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  mdn::ReadLimits limits;
  limits.max_member_bytes = 1 << 24;
  limits.max_values = 1 << 22;
  try {
    const auto a = mdn::parse_npy(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.npy", limits);
    (void)a;
  } catch (const mdn::InputError&) {
  }
  return 0;
}
