#include "read_options.hpp"

#include <fmt/format.h>

#include "commands.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn::cli {

MotionReadOptions ReadFlags::options(bool keep_text) const {
  MotionReadOptions o;
  o.keep_text = keep_text;
  o.allow_nonfinite = fill;
  o.smpl_model = smpl_model;
  if (max_frames > 0) o.limits.max_frames = max_frames;
  if (max_joints > 0) o.limits.max_joints = max_joints;
  if (!units.empty()) {
    if (units == "m") o.unit_mm = 1000;
    else if (units == "cm") o.unit_mm = 10;
    else if (units == "mm") o.unit_mm = 1;
    else if (units == "in" || units == "inch") o.unit_mm = 25.4;
    else {
      try {
        o.unit_mm = std::stod(units);
      } catch (...) {
        throw InputError("--units", "expected m, cm, mm, in or millimetres per unit, found '" + units + "'");
      }
    }
  }
  return o;
}

void add_read_flags(CLI::App* cmd, ReadFlags& f, bool with_fill) {
  cmd->add_option("--units", f.units, "Length unit of BVH files: m, cm, mm, in, or mm per unit (default: guessed from the height)");
  cmd->add_option("--smpl-model", f.smpl_model, "SMPL-format model .npz for the rest skeleton of AMASS files");
  cmd->add_option("--max-frames", f.max_frames, "Refuse files with more frames (default 50,000,000)");
  cmd->add_option("--max-joints", f.max_joints, "Refuse files with more joints (default 10,000)");
  if (with_fill) cmd->add_flag("--fill", f.fill, "Treat NaN/inf values as missing frames and fill them instead of refusing the file");
}

Motion read_input(const Cli& cli, const std::string& path, const ReadFlags& flags, bool keep_text) {
  std::vector<std::string> warnings;
  Motion m = read_motion(path, flags.options(keep_text), &warnings);
  if (!cli.quiet)
    for (const auto& w : warnings) fmt::print(stderr, "warning: {}\n", w);
  return m;
}

void check_output(const std::string& out, const std::vector<std::string>& inputs, bool force) {
  motion_format_of(out);
  ensure_writable_output(out, inputs, force);
}

}  // namespace mdn::cli
