// mdn report --clean C --noisy N --denoised D1 [D2 ...] --out DIR: the HTML/markdown/JSON report.
#include <fmt/format.h>

#include <filesystem>

#include "commands.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/viz/report.hpp"
#include "read_options.hpp"

namespace mdn::cli {

Motion read_same_clip(const std::string& path, const Motion& clean, const ReadFlags& flags) {
  Motion m = read_input(path, flags, false);
  check_comparable(clean, m, path);
  return m;
}

void add_report(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Write an HTML report comparing denoised clips with the clean and noisy ones");
  static std::string clean, noisy, out;
  static std::vector<std::string> denoised, labels, joints;
  static ReadFlags flags;
  cmd->add_option("--clean", clean, "The clean clip")->required();
  cmd->add_option("--noisy", noisy, "The noisy clip")->required();
  cmd->add_option("--denoised", denoised, "Denoised clips")->required();
  cmd->add_option("--labels", labels, "Names of the denoised clips (default: file names)")->delimiter(',');
  cmd->add_option("--joints", joints, "Body joints to compare (default: the clean clip's moving joints)")->delimiter(',');
  cmd->add_option("--out", out, "Output folder")->required();
  add_read_flags(cmd, flags);
  cmd->callback([] {
    ReportInput in;
    in.clean = read_input(clean, flags, false);
    in.noisy = read_same_clip(noisy, in.clean, flags);
    for (size_t i = 0; i < denoised.size(); ++i) {
      in.denoised.push_back(read_same_clip(denoised[i], in.clean, flags));
      in.labels.push_back(i < labels.size() ? labels[i] : std::filesystem::path(denoised[i]).stem().string());
    }
    if (joints.empty()) {
      in.joints = default_body_joints(in.clean);
    } else {
      std::string missing;
      in.joints = joints_by_name(in.clean.skeleton(), joints, &missing);
      if (in.joints.empty()) throw InputError(clean, "has no joint '" + missing + "'");
    }
    const auto r = write_report(in, out);
    if (!globals().quiet) fmt::print("report: {}\n", r.html_path);
  });
}

}  // namespace mdn::cli
