#include "mdn/viz/keypoint_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "mdn/eval/keypoint_feet.hpp"
#include "mdn/eval/keypoint_metrics.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/skeleton_json.hpp"
#include "mdn/viz/foot_plot.hpp"
#include "mdn/viz/metric_table.hpp"
#include "mdn/viz/plot.hpp"
#include "mdn/viz/report.hpp"
#include "mdn/viz/stick_render.hpp"
#include "mdn/viz/viewer_page.hpp"

namespace fs = std::filesystem;

namespace mdn {

namespace {

std::vector<double> per_point_mpjpe(const Keypoints& c, const Keypoints& e, double unit) {
  std::vector<double> out(c.num_points(), 0.0);
  for (int k = 0; k < c.num_points(); ++k) {
    std::vector<std::uint8_t> mask(static_cast<size_t>(c.num_frames()) * c.num_points(), 0);
    for (int f = 0; f < c.num_frames(); ++f) mask[static_cast<size_t>(f) * c.num_points() + k] = 1;
    out[k] = masked_mpjpe(c, e, mask, unit, nullptr);
  }
  return out;
}

}  // namespace

std::string write_keypoint_report(const KeypointReportInput& in, const std::string& folder) {
  fs::create_directories(folder);
  const double unit = keypoint_unit(in.clean);
  const std::string u = in.clean.dims() == 2 ? "px" : unit == 1000 ? "mm" : "units";
  std::vector<const Keypoints*> rows = {&in.noisy};
  std::vector<std::string> names = {"noisy"};
  for (size_t i = 0; i < in.denoised.size(); ++i) rows.push_back(&in.denoised[i]), names.push_back(in.labels.at(i));
  std::vector<KeypointMetrics> metrics;
  for (const Keypoints* r : rows) metrics.push_back(measure_keypoints(in.clean, *r, unit));

  const auto& points = in.clean.layout().point_names();
  Figure bars;
  bars.panel_width = 900;
  bars.panel_height = 300;
  Panel bp;
  bp.title = "MPJPE per point";
  bp.ylabel = u;
  bp.categories = points;
  for (size_t i = 0; i < rows.size(); ++i) bp.series.push_back({names[i], {}, per_point_mpjpe(in.clean, *rows[i], unit), static_cast<int>(i) + 1});
  bars.panels.push_back(bp);
  save_figure(bars, folder + "/mpjpe_per_point.png");

  const std::vector<double> noisy_err = per_point_mpjpe(in.clean, in.noisy, unit);
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return noisy_err[a] > noisy_err[b]; });
  Figure curves;
  curves.columns = in.clean.dims();
  for (int r = 0; r < std::min<int>(3, static_cast<int>(order.size())); ++r)
    for (int c = 0; c < in.clean.dims(); ++c) {
      Panel p;
      p.title = points[order[r]] + " " + std::string(1, "xyz"[c]);
      p.xlabel = "time (s)";
      p.ylabel = in.clean.dims() == 2 ? "pixels" : "file units";
      std::vector<const Keypoints*> all = {&in.clean};
      all.insert(all.end(), rows.begin(), rows.end());
      for (size_t i = 0; i < all.size(); ++i) {
        Series s;
        s.label = i == 0 ? "clean" : names[i - 1];
        for (int f = 0; f < all[i]->num_frames(); ++f) s.x.push_back(f / all[i]->fps()), s.y.push_back(all[i]->point(f, order[r])[c]);
        p.series.push_back(s);
      }
      curves.panels.push_back(p);
    }
  save_figure(curves, folder + "/curves.png");

  std::vector<Clip> clips = {Clip(in.clean)};
  std::vector<std::string> labels = {"clean"};
  for (size_t i = 0; i < rows.size(); ++i) clips.emplace_back(*rows[i]), labels.push_back(names[i]);
  RenderOptions ro;
  ro.labels = labels;
  ro.panel_width = 200;
  ro.panel_height = 260;
  ro.end = std::min(in.clean.num_frames(), in.gif_frames);
  ro.strip_frames = 6;
  render_gif(clips, folder + "/render.gif", ro);
  render_png(clips, folder + "/filmstrip.png", ro);

  MetricTable table;
  table.columns = {{"MPJPE " + u, {}, 1}, {"PA-MPJPE " + u, {}, 1}, {"accel " + u + "/frame²", {}, 2}, {"bone length std " + u, {}, 2}};
  const KeypointFeet feet = clean_feet_of(in.clean);  // 3D, a layout with legs: the foot skate (docs/feet.md)
  if (!feet.empty()) table.columns.push_back({"foot skate mm/frame", {}, 2});
  nlohmann::json jrows = nlohmann::json::array();
  for (size_t i = 0; i < rows.size(); ++i) {
    const KeypointMetrics& m = metrics[i];
    table.rows.push_back(names[i]);
    const double v[4] = {m.mpjpe, m.pa_mpjpe, m.accel, m.bone_std};
    for (int k = 0; k < 4; ++k) table.columns[k].values.push_back(v[k]);
    nlohmann::json row = {{"method", names[i]}, {"mpjpe", m.mpjpe}, {"pa_mpjpe", m.pa_mpjpe}, {"accel", m.accel}, {"bone_std", m.bone_std}, {"unit", u}};
    if (!feet.empty()) {
      const double skate = feet.measure(*rows[i]).skate_mm;
      table.columns[4].values.push_back(skate);
      row["foot_skate_mm"] = skate;
    }
    jrows.push_back(row);
  }
  const std::string recommendation = rows.size() > 1 ? "Recommended: " + recommend(table, 0, 2).why : "";
  write_json_file(folder + "/metrics.json", {{"frames", in.clean.num_frames()}, {"fps", in.clean.fps()}, {"layout", in.clean.layout().name()}, {"rows", jrows}});
  std::vector<std::pair<std::string, std::string>> images = {{"Render (clean | noisy | denoised)", "render.gif"},
                                                             {"Filmstrip", "filmstrip.png"},
                                                             {"Coordinates of the points the noise moves most", "curves.png"},
                                                             {"MPJPE per point", "mpjpe_per_point.png"}};
  if (!feet.empty()) {  // the feet over time, the clean track's contacts shaded
    std::vector<Keypoints> tracks = {in.clean};
    std::vector<std::string> feet_labels = {"clean"};
    for (size_t i = 0; i < rows.size(); ++i) tracks.push_back(*rows[i]), feet_labels.push_back(names[i]);
    Figure fig = foot_figure(tracks, feet_labels, feet.rig);
    fig.panel_width = 560;
    fig.panel_height = 220;
    save_figure(fig, folder + "/feet.png");
    images.emplace_back("Feet: height and speed, the clean track's contacts shaded", "feet.png");
  }
  const std::string about = fmt::format("{} frames at {:g} fps, {} {}D points ({}); the clean track's own bone length std {:.2f} {}.",
                                        in.clean.num_frames(), in.clean.fps(), in.clean.num_points(), in.clean.dims(), in.clean.layout().name(),
                                        measure_keypoints(in.clean, in.clean, unit).clean_bone_std, u);
  std::string md = "# " + in.title + "\n\n" + about + "\n\n" + table_markdown(table) + "\nBold: the best method of each column.\n\n" + recommendation + "\n\n";
  for (const auto& [title, file] : images) md += fmt::format("![{}]({})\n\n", title, file);
  write_file_atomically(folder + "/report.md", md);
  std::string html = "<p>" + html_escape(about) + "</p><h2>Metrics</h2>" + table_html(table) + "<p>Bold: the best method of each column.</p><p><b>" +
                     html_escape(recommendation) + "</b></p>";
  ViewerScene scene;
  scene.reference = 0;
  scene.clips.push_back({"clean", Clip(in.clean), {}});
  for (size_t i = 0; i < rows.size(); ++i)
    scene.clips.push_back({names[i], Clip(*rows[i]), {{"MPJPE " + u, metrics[i].per_frame_mpjpe}, {"accel err " + u + "/f²", metrics[i].per_frame_accel}}});
  html += viewer_section_html(scene, "");
  return write_html_page(folder, in.title, html, images);
}

}  // namespace mdn
