// mdn view FILE... [--out PAGE]: one page with the 3D viewer of the clips, no metrics needed.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/viz/viewer_page.hpp"
#include "read_options.hpp"

namespace mdn::cli {

void add_view(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("view", "Write a page that shows clips (BVH, AMASS, keypoints) in 3D and print its path");
  struct Options {
    std::vector<std::string> files, labels;
    std::string out, title;
    bool force = false;
    ReadFlags flags;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("files", opt->files, "Clips to show, side by side or overlaid")->required();
  cmd->add_option("--out", opt->out, "The page to write (default: FIRST_view.html in the current folder)");
  cmd->add_option("--labels", opt->labels, "Names of the clips (default: file names)")->delimiter(',');
  cmd->add_option("--title", opt->title, "Title of the page (default: the file names)");
  cmd->add_flag("--force", opt->force, "Write the page even where it names one of the inputs");
  add_read_flags(cmd, opt->flags);
  cmd->callback([opt, &cli] {
    namespace fs = std::filesystem;
    if (!opt->labels.empty() && opt->labels.size() != opt->files.size())
      throw InputError("--labels", fmt::format("gives {} names for {} files", opt->labels.size(), opt->files.size()));
    std::string out = opt->out.empty() ? fs::path(opt->files[0]).filename().replace_extension().string() + "_view.html" : opt->out;
    ensure_writable_output(out, opt->files, opt->force);
    require_viewer();  // before reading what may be large files
    ViewerScene scene;
    std::string names;
    for (size_t i = 0; i < opt->files.size(); ++i) {
      const std::string& f = opt->files[i];
      const std::string label = opt->labels.empty() ? fs::path(f).filename().string() : opt->labels[i];
      names += (i ? ", " : "") + label;
      if (is_keypoint_path(f)) {
        scene.clips.push_back({label, Clip(read_keypoint_input(cli, f, opt->flags).clip), {}});
      } else {
        scene.clips.push_back({label, Clip(read_input(cli, f, opt->flags, false)), {}});
      }
    }
    write_viewer_page(out, opt->title.empty() ? "mdn view: " + names : opt->title, scene);
    fmt::print("{}\n", fs::absolute(out).string());
  });
}

}  // namespace mdn::cli
