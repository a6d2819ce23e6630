// mdn report --clean C --noisy N --denoised D1 [D2 ...] --out DIR: the HTML/markdown/JSON report.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "mdn/viz/keypoint_report.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/viz/report.hpp"
#include "read_options.hpp"

namespace mdn::cli {

Motion read_same_clip(const Cli& cli, const std::string& path, const Motion& clean, const ReadFlags& flags) {
  Motion m = read_input(cli, path, flags, false);
  check_comparable(clean, m, path);
  return m;
}

void add_report(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("report", "Write an HTML report comparing denoised clips with the clean and noisy ones");
  struct Options {
    std::string clean, noisy, out;
    std::vector<std::string> denoised, labels, joints;
    ReadFlags flags;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--clean", opt->clean, "The clean clip")->required();
  cmd->add_option("--noisy", opt->noisy, "The noisy clip")->required();
  cmd->add_option("--denoised", opt->denoised, "Denoised clips")->required();
  cmd->add_option("--labels", opt->labels, "Names of the denoised clips (default: file names)")->delimiter(',');
  cmd->add_option("--joints", opt->joints, "Body joints to compare (default: the clean clip's moving joints)")->delimiter(',');
  cmd->add_option("--out", opt->out, "Output folder")->required();
  add_read_flags(cmd, opt->flags);
  cmd->callback([opt, &cli] {
    if (is_keypoint_path(opt->clean)) {
      KeypointReportInput in;
      in.clean = read_keypoint_input(cli, opt->clean, opt->flags).clip;
      auto same = [&](const std::string& path) {
        Keypoints k = read_keypoint_input(cli, path, opt->flags).clip;
        if (k.num_points() != in.clean.num_points() || k.dims() != in.clean.dims() || k.num_frames() != in.clean.num_frames())
          throw InputError(path, fmt::format("has {} frames of {} {}D points, the clean track {} of {} {}D", k.num_frames(), k.num_points(), k.dims(),
                                             in.clean.num_frames(), in.clean.num_points(), in.clean.dims()));
        return k;
      };
      in.noisy = same(opt->noisy);
      for (size_t i = 0; i < opt->denoised.size(); ++i) {
        in.denoised.push_back(same(opt->denoised[i]));
        in.labels.push_back(i < opt->labels.size() ? opt->labels[i] : std::filesystem::path(opt->denoised[i]).stem().string());
      }
      const std::string page = write_keypoint_report(in, opt->out);
      if (!cli.quiet) fmt::print("report: {}\n", page);
      return;
    }
    ReportInput in;
    in.clean = read_input(cli, opt->clean, opt->flags, false);
    in.noisy = read_same_clip(cli, opt->noisy, in.clean, opt->flags);
    for (size_t i = 0; i < opt->denoised.size(); ++i) {
      in.denoised.push_back(read_same_clip(cli, opt->denoised[i], in.clean, opt->flags));
      in.labels.push_back(i < opt->labels.size() ? opt->labels[i] : std::filesystem::path(opt->denoised[i]).stem().string());
    }
    if (opt->joints.empty()) {
      in.joints = default_body_joints(in.clean);
    } else {
      in.joints = joints_by_name(in.clean.skeleton(), opt->joints, opt->clean);
    }
    const auto r = write_report(in, opt->out);
    for (const auto& w : r.warnings) fmt::print(stderr, "warning: {}\n", w);
    if (!cli.quiet) fmt::print("report: {}\n", r.html_path);
  });
}

}  // namespace mdn::cli
