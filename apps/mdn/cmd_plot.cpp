// mdn plot IN [IN2 ...] --joints NAMES --out FILE.{png,svg}: rotation curves over time; --feet:
// foot heights and speeds with the contacts shaded.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/viz/foot_plot.hpp"
#include "mdn/viz/plot.hpp"
#include "read_options.hpp"

namespace mdn::cli {

void add_plot(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("plot", "Plot joint rotation curves of several clips overlaid");
  struct Options {
    std::vector<std::string> inputs, joints;
    std::string out;
    bool euler = false, force = false, feet = false;
    std::vector<std::string> ankles;
    int width = 420, height = 240;
    ReadFlags flags;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("IN", opt->inputs, "Clips (.bvh/.npz) with the same skeleton, or keypoint clips of one layout")->required();
  auto* joints = cmd->add_option("--joints", opt->joints, "Joints to plot (comma-separated); keypoints: point names")->delimiter(',');
  auto* feet = cmd->add_flag("--feet", opt->feet, "Instead: each foot point's height above the ground and speed, the first clip's contacts shaded (docs/feet.md)");
  cmd->add_option("--ankles", opt->ankles, "With --feet: the ankle joints, where their names do not say foot/ankle/toe")->delimiter(',');
  joints->excludes(feet);
  cmd->add_option("--out", opt->out, "Output .png or .svg")->required();
  cmd->add_flag("--euler", opt->euler, "Plot each joint's Euler channels (in its own order) instead of axis-angle components");
  cmd->add_option("--panel-width", opt->width, "Pixels per panel, horizontally")->capture_default_str();
  cmd->add_option("--panel-height", opt->height, "Pixels per panel, vertically")->capture_default_str();
  cmd->add_flag("--force", opt->force, "Allow OUT to be one of the inputs");
  add_read_flags(cmd, opt->flags);
  cmd->callback([opt, &cli] {
    const std::string ext = std::filesystem::path(opt->out).extension().string();
    if (ext != ".png" && ext != ".svg") throw InputError(opt->out, "plot writes .png or .svg");
    ensure_writable_output(opt->out, opt->inputs, opt->force);
    if (!opt->feet && opt->joints.empty()) throw InputError("plot", "give --joints NAMES or --feet");
    std::vector<std::string> labels;
    for (const auto& in : opt->inputs) labels.push_back(std::filesystem::path(in).filename().string());
    // --feet: each clip's foot points (of rotations on a skeleton, or of 3D keypoints) over time.
    const auto plot_feet = [&](const auto& clips, const FootRig& rig, const char* kind) {
      Figure fig = foot_figure(clips, labels, rig);
      fig.panel_width = opt->width;
      fig.panel_height = opt->height;
      save_figure(fig, opt->out);
      if (!cli.quiet) fmt::print(stderr, "plot: {} foot points of {} {}(s), contacts of {} shaded -> {}\n", rig.points.size(), clips.size(), kind, labels[0], opt->out);
    };
    if (is_keypoint_path(opt->inputs[0])) {  // keypoints: each named point's coordinates over time
      std::vector<KeypointFile> files;
      for (const auto& in : opt->inputs) files.push_back(read_keypoint_input(cli, in, opt->flags));
      if (opt->feet) {  // 3D points of a layout with legs
        std::vector<Keypoints> clips;
        for (const auto& f : files) clips.push_back(f.clip);
        return plot_feet(clips, keypoint_legs_to_pin(files[0].clip.layout(), opt->inputs[0]), "keypoint clip");
      }
      Figure fig;
      fig.columns = files[0].clip.dims();
      fig.panel_width = opt->width;
      fig.panel_height = opt->height;
      for (const auto& pn : opt->joints)
        for (int c = 0; c < files[0].clip.dims(); ++c) {
          Panel p;
          p.title = pn + " " + std::string(1, "xyz"[c]);
          p.xlabel = "time (s)";
          p.ylabel = files[0].clip.dims() == 2 ? "pixels" : "file units";
          for (size_t i = 0; i < files.size(); ++i) {
            const Keypoints& k = files[i].clip;
            const int point = k.layout().find(pn);
            if (point < 0) throw InputError(opt->inputs[i], "has no point '" + pn + "' (layout " + k.layout().name() + ")");
            if (k.dims() != files[0].clip.dims()) throw InputError(opt->inputs[i], "has other dimensions than " + opt->inputs[0]);
            Series ser;
            ser.label = std::filesystem::path(opt->inputs[i]).filename().string();
            for (int f = 0; f < k.num_frames(); ++f) {
              ser.x.push_back(f / k.fps());
              ser.y.push_back(k.point(f, point)[c]);  // NaN where missing: a gap in the line
            }
            p.series.push_back(ser);
          }
          fig.panels.push_back(p);
        }
      save_figure(fig, opt->out);
      if (!cli.quiet) fmt::print(stderr, "plot: {} point(s) of {} keypoint clip(s) -> {}\n", opt->joints.size(), files.size(), opt->out);
      return;
    }
    std::vector<Motion> clips;
    for (const auto& in : opt->inputs) clips.push_back(read_input(cli, in, opt->flags, false));
    if (opt->feet) {
      const FootRig rig = find_foot_rig(clips[0].skeleton(), opt->ankles, opt->inputs[0]);
      if (rig.empty()) throw InputError(opt->inputs[0], "no legs found (no joint named like a foot or ankle); name the ankles with --ankles");
      return plot_feet(clips, rig, "clip");
    }
    Figure fig;
    fig.columns = 3;
    fig.panel_width = opt->width;
    fig.panel_height = opt->height;
    for (const auto& jn : opt->joints) {
      std::vector<std::vector<std::vector<double>>> values;  // clip, component, frame
      std::vector<std::string> comp_names;
      for (size_t c = 0; c < clips.size(); ++c) {
        const int j = clips[c].skeleton().find(jn);
        if (j < 0) throw InputError(opt->inputs[c], "has no joint '" + jn + "'");
        std::vector<std::vector<double>> comps(3);
        if (opt->euler && clips[c].skeleton().has_full_rotation(j)) {
          const EulerOrder order = clips[c].skeleton().euler_order(j);
          Vec3 prev = Vec3::Zero();
          for (int f = 0; f < clips[c].num_frames(); ++f) {
            prev = quat_to_euler_near(order, clips[c].rotation(f, j), prev);
            for (int k = 0; k < 3; ++k) comps[k].push_back(prev[k] * 180 / M_PI);
          }
          if (c == 0)
            for (int k = 0; k < 3; ++k) comp_names.push_back(std::string(1, "XYZ"[static_cast<int>(order[k])]) + "rotation");
        } else {
          const PoseMatrix p = body_pose(clips[c], {j});
          for (int f = 0; f < p.rows(); ++f)
            for (int k = 0; k < 3; ++k) comps[k].push_back(p(f, k) * 180 / M_PI);
          if (c == 0) comp_names = {"axis-angle x", "axis-angle y", "axis-angle z"};
        }
        values.push_back(comps);
      }
      for (int k = 0; k < 3; ++k) {
        Panel p;
        p.title = jn + " " + comp_names[k];
        p.xlabel = "time (s)";
        p.ylabel = "degrees";
        for (size_t c = 0; c < clips.size(); ++c) {
          Series s;
          s.label = std::filesystem::path(opt->inputs[c]).filename().string();
          for (size_t f = 0; f < values[c][k].size(); ++f) {
            s.x.push_back(f / clips[c].fps());
            s.y.push_back(values[c][k][f]);
          }
          p.series.push_back(s);
        }
        fig.panels.push_back(p);
      }
    }
    save_figure(fig, opt->out);
    if (!cli.quiet)
      fmt::print(stderr, "plot: {} joint(s) of {} clip(s) -> {} ({}x{})\n", opt->joints.size(), clips.size(), opt->out, fig.columns * opt->width,
                 ((static_cast<int>(fig.panels.size()) + fig.columns - 1) / fig.columns) * opt->height);
  });
}

}  // namespace mdn::cli
