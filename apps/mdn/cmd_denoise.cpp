// mdn denoise IN OUT --method NAME[:key=value...]: clean a clip with any registered method.
#include <fmt/format.h>

#include <chrono>

#include "commands.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/denoise/clip_denoise.hpp"
#include "mdn/denoise/registry.hpp"
#include "mdn/io/input_error.hpp"
#include "method_context.hpp"
#include "read_options.hpp"

namespace mdn::cli {

void add_denoise(CLI::App& app) {
  auto* cmd = app.add_subcommand("denoise", "Denoise a BVH or AMASS .npz clip");
  static std::string in, out, method;
  static bool force = false, keep_root = false;
  static std::vector<std::string> joints;
  static ReadFlags flags;
  static ModelFlags models;
  cmd->add_option("IN", in, "Input .bvh or .npz")->required();
  cmd->add_option("OUT", out, "Output .bvh or .npz")->required();
  cmd->add_option("--method", method, "Method, optionally with parameters: gaussian:sigma=2 (see `mdn methods`); default: the best shipped one");
  cmd->add_option("--joints", joints, "Joints to denoise (default: the method's body joints, or the clip's moving joints)")->delimiter(',');
  cmd->add_flag("--keep-root", keep_root, "Leave root translation and orientation as they are");
  cmd->add_flag("--force", force, "Allow OUT to be the same file as IN");
  add_read_flags(cmd, flags, true);
  add_model_flags(cmd, models);
  cmd->callback([] {
    check_output(out, {in}, force);
    const std::string m = method.empty() ? default_method() : method;
    auto denoiser = make_method(m, models);
    Motion clip = read_input(in, flags);
    if (flags.fill) clip = fill_nonfinite(clip, in);
    std::vector<int> body = resolve_joints(*denoiser, clip, joints, in);
    const auto t0 = std::chrono::steady_clock::now();
    Motion result = denoise_clip(*denoiser, clip, body, ClipDenoiseOptions{keep_root});
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_motion(result, out);
    if (!globals().quiet)
      fmt::print(stderr, "denoise: {} on {} joints, {} frames in {:.1f} ms -> {}\n", denoiser->name(), body.size(), clip.num_frames(),
                 secs * 1000, out);
  });
}

}  // namespace mdn::cli
