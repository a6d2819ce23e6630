// mdn convert IN OUT: between BVH and AMASS npz where the skeleton allows; --to-keypoints: a
// motion's joint positions as a keypoint track.
#include <memory>

#include "commands.hpp"
#include "mdn/eval/keypoints_from_motion.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/keypoint_files.hpp"
#include "read_options.hpp"

namespace mdn::cli {

void add_convert(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("convert", "Convert between BVH and AMASS/SMPL .npz (the extension picks the format)");
  struct Options {
    std::string in, out, layout;
    bool force = false;
    ReadFlags flags;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("IN", opt->in, "Input .bvh or .npz")->required();
  cmd->add_option("OUT", opt->out, "Output .bvh or .npz")->required();
  cmd->add_option("--to-keypoints", opt->layout, "Write the joints' world positions as a keypoint track of this layout (h36m-17, coco-17; mm) to OUT (.npy, .npz, .csv)");
  cmd->add_flag("--force", opt->force, "Allow OUT to be the same file as IN");
  add_read_flags(cmd, opt->flags);
  cmd->callback([opt, &cli] {
    if (!opt->layout.empty()) {
      const KeypointFormat format = keypoint_format_of(opt->out);
      if (format == KeypointFormat::OpenPose) throw InputError(opt->out, "keypoints from a motion go to .npy, .npz or .csv");
      ensure_writable_output(opt->out, {opt->in}, opt->force);
      const Motion m = read_input(cli, opt->in, opt->flags, false);
      const KeypointFile like = keypoint_file_of(keypoints_from_motion(m, opt->layout, opt->in), format);
      write_keypoints(like.clip, like, opt->out);
      return;
    }
    check_output(opt->out, {opt->in}, opt->force);
    Motion m = read_input(cli, opt->in, opt->flags);
    write_motion(m, opt->out);
  });
}

}  // namespace mdn::cli
