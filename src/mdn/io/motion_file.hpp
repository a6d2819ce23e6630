// Reading and writing a motion by file name: the extension picks the format (.bvh, or .npz for
// AMASS/SMPL). Writers are atomic.
// Public header (include/mdn/mdn.hpp).
#pragma once

#include <string>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/io/limits.hpp"

namespace mdn {

struct MotionReadOptions {
  bool keep_text = true;
  bool allow_nonfinite = false;
  double unit_mm = -1.0;       // < 0: guess (BVH) or metres (AMASS)
  std::string smpl_model;      // AMASS: SMPL-format model .npz for the rest offsets (optional)
  ReadLimits limits;
};

enum class MotionFormat { Bvh, Amass };

/// Format from the extension; InputError for an unknown one.
MotionFormat motion_format_of(const std::string& path);

Motion read_motion(const std::string& path, const MotionReadOptions& options = {},
                   std::vector<std::string>* warnings = nullptr);
void write_motion(const Motion& motion, const std::string& path);

}  // namespace mdn
