// mdn convert IN OUT: between BVH and AMASS npz where the skeleton allows.
#include <memory>

#include "commands.hpp"
#include "read_options.hpp"

namespace mdn::cli {

void add_convert(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("convert", "Convert between BVH and AMASS/SMPL .npz (the extension picks the format)");
  struct Options {
    std::string in, out;
    bool force = false;
    ReadFlags flags;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("IN", opt->in, "Input .bvh or .npz")->required();
  cmd->add_option("OUT", opt->out, "Output .bvh or .npz")->required();
  cmd->add_flag("--force", opt->force, "Allow OUT to be the same file as IN");
  add_read_flags(cmd, opt->flags);
  cmd->callback([opt, &cli] {
    check_output(opt->out, {opt->in}, opt->force);
    Motion m = read_input(cli, opt->in, opt->flags);
    write_motion(m, opt->out);
  });
}

}  // namespace mdn::cli
