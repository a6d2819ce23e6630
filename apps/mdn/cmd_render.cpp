// mdn render IN [IN2 ...] --out FILE.{png,gif}: stick figures side by side.
#include <fmt/format.h>

#include <filesystem>

#include "commands.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/viz/stick_render.hpp"
#include "read_options.hpp"

namespace mdn::cli {

namespace {
void parse_range(const std::string& s, int& a, int& b) {
  if (s.empty()) return;
  const auto c = s.find(':');
  try {
    if (c == std::string::npos) throw std::invalid_argument("");
    a = c == 0 ? 0 : std::stoi(s.substr(0, c));
    b = c + 1 >= s.size() ? -1 : std::stoi(s.substr(c + 1));
  } catch (...) {
    throw InputError("--frames", "expected A:B (frame numbers, either may be empty), found '" + s + "'");
  }
  if (a < 0 || (b >= 0 && b <= a)) throw InputError("--frames", "expected 0 <= A < B, found '" + s + "'");
}
}  // namespace

void add_render(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render clips as stick figures side by side (PNG filmstrip or GIF animation)");
  static std::vector<std::string> inputs;
  static std::string out, frames, view = "front";
  static RenderOptions o;
  static ReadFlags flags;
  static bool force = false;
  cmd->add_option("IN", inputs, "Clips (.bvh/.npz), drawn left to right with the same camera")->required();
  cmd->add_option("--out", out, "Output .png (filmstrip) or .gif (animation)")->required();
  cmd->add_option("--frames", frames, "Frame range A:B (default: all)");
  cmd->add_option("--view", view, "front | side | top")->capture_default_str();
  cmd->add_option("--strip-frames", o.strip_frames, "PNG: frames in the filmstrip")->capture_default_str();
  cmd->add_option("--step", o.gif_step, "GIF: draw every N-th frame")->capture_default_str();
  cmd->add_option("--panel-width", o.panel_width, "Pixels per figure, horizontally")->capture_default_str();
  cmd->add_option("--panel-height", o.panel_height, "Pixels per figure, vertically")->capture_default_str();
  cmd->add_flag("--force", force, "Allow OUT to be one of the inputs");
  add_read_flags(cmd, flags);
  cmd->callback([] {
    const std::string ext = std::filesystem::path(out).extension().string();
    if (ext != ".png" && ext != ".gif") throw InputError(out, "render writes .png or .gif");
    ensure_writable_output(out, inputs, force);
    parse_range(frames, o.begin, o.end);
    o.view = view;
    if (view != "front" && view != "side" && view != "top") throw InputError("--view", "expected front, side or top, found '" + view + "'");
    if (o.panel_width < 32 || o.panel_height < 32 || o.panel_width > 4000 || o.panel_height > 4000 || o.strip_frames < 1 || o.strip_frames > 200)
      throw InputError("--panel-width/--panel-height/--strip-frames", "out of range");
    std::vector<Motion> clips;
    o.labels.clear();
    for (const auto& in : inputs) {
      clips.push_back(read_input(in, flags, false));
      o.labels.push_back(std::filesystem::path(in).filename().string());
    }
    if (ext == ".png")
      render_png(clips, out, o);
    else
      render_gif(clips, out, o);
    const auto [w, h] = render_size(static_cast<int>(clips.size()), o, ext == ".gif");
    if (!globals().quiet) fmt::print(stderr, "render: {} clip(s) -> {} ({}x{})\n", clips.size(), out, w, h);
  });
}

}  // namespace mdn::cli
