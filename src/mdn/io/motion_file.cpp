#include "mdn/io/motion_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "mdn/io/amass.hpp"
#include "mdn/io/bvh.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

MotionFormat motion_format_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".bvh") return MotionFormat::Bvh;
  if (ext == ".npz") return MotionFormat::Amass;
  throw InputError(path, "unknown motion format '" + ext + "' (expected .bvh or .npz)");
}

Motion read_motion(const std::string& path, const MotionReadOptions& o, std::vector<std::string>* warnings) {
  if (motion_format_of(path) == MotionFormat::Bvh) {
    BvhReadOptions b;
    b.keep_text = o.keep_text;
    b.allow_nonfinite = o.allow_nonfinite;
    b.unit_mm = o.unit_mm;
    b.limits = o.limits;
    return read_bvh(path, b, warnings);
  }
  AmassReadOptions a;
  a.allow_nonfinite = o.allow_nonfinite;
  a.smpl_model = o.smpl_model;
  a.limits = o.limits;
  return read_amass(path, a);
}

void write_motion(const Motion& motion, const std::string& path) {
  if (motion_format_of(path) == MotionFormat::Bvh)
    write_bvh(motion, path);
  else
    write_amass(motion, path);
}

}  // namespace mdn
