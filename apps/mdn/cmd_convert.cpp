// mdn convert IN OUT: between BVH and AMASS npz where the skeleton allows.
#include "commands.hpp"
#include "read_options.hpp"

namespace mdn::cli {

void add_convert(CLI::App& app) {
  auto* cmd = app.add_subcommand("convert", "Convert between BVH and AMASS/SMPL .npz (the extension picks the format)");
  static std::string in, out;
  static bool force = false;
  static ReadFlags flags;
  cmd->add_option("IN", in, "Input .bvh or .npz")->required();
  cmd->add_option("OUT", out, "Output .bvh or .npz")->required();
  cmd->add_flag("--force", force, "Allow OUT to be the same file as IN");
  add_read_flags(cmd, flags);
  cmd->callback([] {
    check_output(out, {in}, force);
    Motion m = read_input(in, flags);
    write_motion(m, out);
  });
}

}  // namespace mdn::cli
