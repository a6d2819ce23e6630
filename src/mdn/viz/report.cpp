#include "mdn/viz/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <numeric>

#include "mdn/io/atomic_file.hpp"
#include "mdn/io/skeleton_json.hpp"
#include "mdn/viz/foot_plot.hpp"
#include "mdn/viz/metric_table.hpp"
#include "mdn/viz/plot.hpp"
#include "mdn/viz/stick_render.hpp"
#include "mdn/viz/viewer_page.hpp"

namespace mdn {

namespace fs = std::filesystem;

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) | static_cast<unsigned char>(in[i + 2]);
    out += t[v >> 18];
    out += t[(v >> 12) & 63];
    out += t[(v >> 6) & 63];
    out += t[v & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += t[v >> 18];
    out += t[(v >> 12) & 63];
    out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

MetricTable metric_table(const std::vector<ClipComparison>& rows, const PoseMatrix& clean) {
  MetricTable t;
  const bool feet = !rows.empty() && rows[0].has_feet;
  t.columns = {{"MSE", {}, 5}, {"grad", {}, 5, mean_squared_gradient(clean)}, {"lap", {}, 5, mean_squared_laplacian(clean)}, {"MPJPE mm", {}, 1},
               {"accel mm/f²", {}, 2}, {"MPJPE p95", {}, 1}, {"MPJPE max", {}, 1}, {"ms/clip", {}, 1}};
  if (feet) {
    for (const char* h : {"foot skate mm/f", "skating %", "penetration %", "depth mm"}) t.columns.push_back({h, {}, 1});
    t.columns[8].decimals = 2;
  }
  for (const auto& c : rows) {
    t.rows.push_back(c.row.method);
    std::vector<double> v = {c.row.mse, c.row.grad, c.row.lap, c.row.mpjpe_mm, c.row.accel, c.row.mpjpe_p95, c.row.mpjpe_max,
                             c.row.ms_per_clip > 0 ? c.row.ms_per_clip : NAN};
    if (feet)
      for (double x : {c.row.feet.skate_mm, 100 * c.row.feet.skate_ratio, 100 * c.row.feet.penetration, c.row.feet.penetration_mm}) v.push_back(x);
    for (size_t k = 0; k < v.size(); ++k) t.columns[k].values.push_back(v[k]);
  }
  return t;
}

}  // namespace

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

ReportOutput write_report(const ReportInput& in, const std::string& folder) {
  fs::create_directories(folder);
  ReportOutput out;
  out.rows.push_back(compare_clip(in.clean, in.noisy, in.joints, "noisy"));
  for (size_t i = 0; i < in.denoised.size(); ++i) {
    check_comparable(in.clean, in.denoised[i], in.labels.at(i));
    out.rows.push_back(compare_clip(in.clean, in.denoised[i], in.joints, in.labels[i]));
    if (i < in.ms_per_clip.size()) out.rows.back().row.ms_per_clip = in.ms_per_clip[i];
  }
  const Skeleton& sk = in.clean.skeleton();
  const double fps = in.clean.fps();
  const int T = in.clean.num_frames();
  std::vector<double> secs(T);
  for (int t = 0; t < T; ++t) secs[t] = t / fps;
  const PoseMatrix pc = body_pose(in.clean, in.joints), pn = body_pose(in.noisy, in.joints);
  std::vector<PoseMatrix> pd;
  for (const auto& d : in.denoised) pd.push_back(body_pose(d, in.joints));

  // Curves of the three joints whose rotation the noise changed most.
  std::vector<std::pair<double, int>> affected;
  for (size_t k = 0; k < in.joints.size(); ++k)
    affected.push_back({(pn.middleCols(3 * k, 3) - pc.middleCols(3 * k, 3)).array().square().mean(), static_cast<int>(k)});
  std::sort(affected.rbegin(), affected.rend());
  Figure curves;
  curves.columns = 3;
  curves.panel_width = 380;
  curves.panel_height = 220;
  const char* comp[3] = {"x", "y", "z"};
  for (size_t a = 0; a < std::min<size_t>(3, affected.size()); ++a) {
    const int k = affected[a].second;
    for (int c = 0; c < 3; ++c) {
      Panel p;
      p.title = fmt::format("{} axis-angle {}", sk.joint(in.joints[k]).name, comp[c]);
      p.xlabel = "time (s)";
      p.ylabel = "degrees";
      auto series = [&](const std::string& label, const PoseMatrix& m) {
        Series s{label, secs, {}};
        for (int t = 0; t < T; ++t) s.y.push_back(m(t, 3 * k + c) * 180.0 / M_PI);
        p.series.push_back(s);
      };
      series("clean", pc);
      series("noisy", pn);
      for (size_t i = 0; i < pd.size(); ++i) series(in.labels[i], pd[i]);
      curves.panels.push_back(p);
    }
  }
  save_figure(curves, folder + "/curves.png");

  Figure bars;
  bars.panel_width = 900;
  bars.panel_height = 300;
  Panel bp;
  bp.title = "MPJPE per joint";
  bp.ylabel = "mm";
  for (int j = 0; j < sk.num_joints(); ++j) bp.categories.push_back(sk.joint(j).name);
  for (size_t i = 0; i < out.rows.size(); ++i)  // colours as in the curves, where the clean clip comes first
    bp.series.push_back({out.rows[i].row.method, {}, out.rows[i].metrics.per_joint_mpjpe, static_cast<int>(i) + 1});
  bars.panels.push_back(bp);
  save_figure(bars, folder + "/mpjpe_per_joint.png");

  Figure va;
  va.columns = 2;
  va.panel_width = 560;
  va.panel_height = 260;
  Panel pv, pa;
  pv.title = "mean joint speed";
  pa.title = "mean joint acceleration";
  pv.xlabel = pa.xlabel = "time (s)";
  pv.ylabel = "mm / frame";
  pa.ylabel = "mm / frame^2";
  std::vector<double> cs, ca;
  motion_speed_accel(in.clean, cs, ca);
  pv.series.push_back({"clean", secs, cs});
  pa.series.push_back({"clean", secs, ca});
  for (const auto& r : out.rows) {
    pv.series.push_back({r.row.method, secs, r.speed_mm});
    pa.series.push_back({r.row.method, secs, r.accel_mm});
  }
  va.panels = {pv, pa};
  save_figure(va, folder + "/speed_acceleration.png");

  std::vector<Motion> clips = {in.clean, in.noisy};
  std::vector<std::string> labels = {"clean", "noisy"};
  for (size_t i = 0; i < in.denoised.size(); ++i) {
    Motion shown = in.clean;  // the denoised body on the clean root, as measured
    set_body_pose(shown, in.joints, pd[i]);
    clips.push_back(shown);
    labels.push_back(in.labels[i]);
  }
  Motion noisy_shown = in.clean;
  set_body_pose(noisy_shown, in.joints, pn);
  clips[1] = noisy_shown;
  RenderOptions ro;
  ro.labels = labels;
  ro.panel_width = 200;
  ro.panel_height = 260;
  ro.end = std::min(T, in.gif_frames);
  ro.strip_frames = 6;
  render_gif(clips, folder + "/render.gif", ro);
  render_png(clips, folder + "/filmstrip.png", ro);
  const FootRig rig = find_foot_rig(sk);
  std::vector<std::string> images = {"render.gif", "filmstrip.png", "curves.png", "mpjpe_per_joint.png", "speed_acceleration.png"};
  if (!rig.empty()) {
    std::vector<Motion> as_given = {in.clean, in.noisy};  // the feet where each clip puts them, root included
    as_given.insert(as_given.end(), in.denoised.begin(), in.denoised.end());
    Figure feet = foot_figure(as_given, labels, rig);
    feet.panel_width = 560;
    feet.panel_height = 220;
    save_figure(feet, folder + "/feet.png");
    images.push_back("feet.png");
  }

  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : out.rows)
    rows.push_back({{"method", r.row.method}, {"mse", r.row.mse}, {"grad", r.row.grad}, {"lap", r.row.lap}, {"mpjpe_mm", r.row.mpjpe_mm},
                    {"accel", r.row.accel}, {"ms_per_clip", r.row.ms_per_clip}, {"mpjpe_p95_mm", r.row.mpjpe_p95}, {"mpjpe_max_mm", r.row.mpjpe_max},
                    {"foot_skate_mm", r.row.feet.skate_mm}, {"foot_skating_ratio", r.row.feet.skate_ratio}, {"penetration", r.row.feet.penetration},
                    {"penetration_mm", r.row.feet.penetration_mm}});

  const MetricTable table = metric_table(out.rows, pc);
  const std::string best_note = fmt::format("Bold: the best method of each column (grad and lap: the nearest to the clean clip's own, {:.5f} and {:.5f}).",
                                            *table.columns[1].target, *table.columns[2].target);
  std::string recommendation;
  if (out.rows.size() > 1) {
    const Recommendation rec = recommend(table, 3, 4);
    recommendation = "Recommended: " + rec.why;
    out.recommended = out.rows[rec.row].row.method;
  }
  write_json_file(folder + "/metrics.json", {{"frames", T}, {"fps", fps}, {"joints", joint_names(sk, in.joints)}, {"rows", rows}, {"notes", in.notes},
                                             {"recommended", out.recommended}});
  std::string md = "# " + in.title + "\n\n";
  for (const auto& n : in.notes) md += n + "\n\n";
  md += fmt::format("{} frames at {:g} fps, {} body joints compared (the clean clip's root and other joints are used for every row).\n\n", T, fps,
                    in.joints.size());
  md += table_markdown(table) + "\n" + best_note + "\n\n" + recommendation + "\n\n";
  for (const auto& img : images) md += fmt::format("![{}]({})\n\n", img, img);
  write_file_atomically(folder + "/report.md", md);

  std::string html;
  for (const auto& n : in.notes) html += "<p>" + html_escape(n) + "</p>";
  html += fmt::format("<p>{} frames at {:g} fps, {} body joints compared; every row uses the clean clip's root and non-body joints.</p>", T, fps,
                      in.joints.size());
  html += "<h2>Metrics</h2>" + table_html(table) + "<p>" + html_escape(best_note) + "</p><p><b>" + html_escape(recommendation) + "</b></p>";
  ViewerScene scene;
  scene.reference = 0;
  for (size_t i = 0; i < clips.size(); ++i) {
    ViewerClip vc{labels[i], Clip(clips[i]), {}};
    if (i > 0) vc.metrics = {{"MPJPE mm", out.rows[i - 1].metrics.per_frame_mpjpe}, {"accel err mm/f²", out.rows[i - 1].accel_error_mm}};
    scene.clips.push_back(std::move(vc));
  }
  html += viewer_section_html(scene, "Each clip as the GIF shows it: the body pose on the clean clip's root.", &out.warnings);
  const std::vector<std::pair<std::string, std::string>> imgs = {{"Render (clean | noisy | denoised)", "render.gif"},
                                                                 {"Filmstrip", "filmstrip.png"},
                                                                 {"Rotation curves of the most affected joints", "curves.png"},
                                                                 {"MPJPE per joint", "mpjpe_per_joint.png"},
                                                                 {"Speed and acceleration over time", "speed_acceleration.png"},
                                                                 {"Feet: height and speed, the clean clip's contacts shaded", "feet.png"}};
  std::vector<std::pair<std::string, std::string>> shown;
  for (const auto& img : imgs)
    if (std::find(images.begin(), images.end(), img.second) != images.end()) shown.push_back(img);
  out.html_path = write_html_page(folder, in.title, html, shown);
  return out;
}

std::string write_html_page(const std::string& folder, const std::string& title, const std::string& body_html,
                            const std::vector<std::pair<std::string, std::string>>& images) {
  std::string html = "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>" + html_escape(title) +
                     "</title><style>body{font-family:sans-serif;max-width:1200px;margin:2em auto;color:#222}"
                     "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px 8px;text-align:right}"
                     "td:first-child,th:first-child{text-align:left}td.best{background:#e8f4e8}img{max-width:100%;margin:0.5em 0}</style></head><body>";
  html += "<h1>" + html_escape(title) + "</h1>" + body_html;
  for (const auto& [heading, file] : images) {
    const std::string bytes = read_file(folder + "/" + file, 256ull << 20);
    const std::string mime = file.size() > 4 && file.substr(file.size() - 4) == ".gif" ? "image/gif" : "image/png";
    html += "<h2>" + heading + "</h2><img alt=\"" + file + "\" src=\"data:" + mime + ";base64," + base64(bytes) + "\">";
  }
  html += "</body></html>\n";
  const std::string path = folder + "/report.html";
  write_file_atomically(path, html);
  return path;
}

}  // namespace mdn
