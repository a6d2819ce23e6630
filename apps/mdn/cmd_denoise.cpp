// mdn denoise IN OUT --method NAME[:key=value...]: clean a clip with any registered method; or, given
// folders, globs or several files, a batch into an output folder (denoise_batch.hpp).
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "denoise_batch.hpp"
#include "denoise_file.hpp"
#include "mdn/io/file_batch.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn::cli {

void add_denoise(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("denoise", "Denoise a BVH or AMASS .npz clip or a keypoint track; or folders of them into a folder");
  struct Options {
    std::vector<std::string> paths;
    bool force = false;
    DenoiseFlags flags;
    BatchFlags batch;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("IN...OUT", opt->paths,
                  "IN OUT: a .bvh or AMASS .npz, or keypoints (.npy, .npz, .csv, a folder of OpenPose JSON), to a file of the same kind "
                  "(.bvh or .npz; keypoints .npy, .npz, .csv or, from OpenPose, a new folder). Several INs, a folder of clips or a quoted glob: "
                  "a batch, OUT a folder where the inputs' tree is mirrored")
      ->required()
      ->expected(2, -1);
  cmd->add_option("--method", opt->flags.method, "Method, optionally with parameters: gaussian:sigma=2 (see `mdn methods`); default: the best shipped one for the clip (the CMU model on its skeleton, the skeleton-agnostic model on other human figures, the best classical filter otherwise)");
  cmd->add_option("--joints", opt->flags.joints, "Joints to denoise (default: the method's body joints, or the clip's moving joints)")->delimiter(',');
  cmd->add_flag("--keep-root", opt->flags.keep_root, "Leave root translation and orientation as they are");
  cmd->add_flag("--keep-contacts", opt->flags.keep_contacts, "Pin each foot while it touches the ground (contacts detected on the input; two-bone leg IK, blended in and out; docs/feet.md)");
  cmd->add_option("--ankles", opt->flags.feet, "With --keep-contacts: the ankle joints, where their names do not say foot/ankle/toe")->delimiter(',');
  cmd->add_flag("--force", opt->force, "Allow OUT to be the same file as IN");
  cmd->add_option("-j,--jobs", opt->batch.jobs, "Batch: files denoised at once (threads)")->capture_default_str();
  cmd->add_option("--shard", opt->batch.shard, "Batch: take only the K-th of N deterministic slices of the file list (K/N, 1 <= K <= N), for a job array over machines");
  cmd->add_option("--ext", opt->batch.extensions, "Batch: the extensions taken from folders")->delimiter(',')->capture_default_str();
  cmd->add_flag("--redo", opt->batch.redo, "Batch: denoise again the files whose output exists (default: skip them, so that a killed run resumes)");
  cmd->add_option("--summary", opt->batch.summary, "Batch: where the JSON summary goes (default OUT/denoise-summary.json, or OUT/denoise-summary-K-of-N.json with --shard)");
  add_read_flags(cmd, opt->flags.read, true);
  add_model_flags(cmd, opt->flags.models);
  cmd->callback([opt, &cli] {
    std::vector<std::string> inputs(opt->paths.begin(), opt->paths.end() - 1);
    const std::string out = opt->paths.back();
    if (is_batch_input(inputs)) return run_denoise_batch(cli, opt->flags, opt->batch, inputs, out);
    if (!opt->batch.shard.empty()) throw InputError("--shard", "takes a batch: folders, globs or several files, and an output folder");
    const std::string& in = inputs.front();
    check_output(out, {in}, opt->force);
    MethodPicker methods(cli, opt->flags);  // a bad method fails before the file is read
    const DenoiseFileReport r = denoise_file(opt->flags, methods, in, out);
    if (!cli.quiet) {
      for (const auto& w : r.warnings) fmt::print(stderr, "warning: {}\n", w);
      fmt::print(stderr, "denoise: {} on {}, {} frames in {:.1f} ms -> {}\n", r.method, r.what, r.frames, r.seconds * 1000, out);
      if (r.pins) fmt::print(stderr, "{}\n", pins_line(*r.pins));
    }
  });
}

}  // namespace mdn::cli
