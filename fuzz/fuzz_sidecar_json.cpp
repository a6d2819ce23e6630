// A model sidecar: JSON text, then the skeleton and the pose space read from it.
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "mdn/data/pose_space.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/skeleton_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto j = nlohmann::json::parse(reinterpret_cast<const char*>(data), reinterpret_cast<const char*>(data) + size, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    if (j.is_object() && j.contains("skeleton")) (void)mdn::skeleton_from_json(j["skeleton"], "fuzz.json");
    (void)mdn::PoseSpace::from_json(j, "fuzz.json");
  } catch (const mdn::InputError&) {
  }
  return 0;
}
