#include "mdn/viz/viewer_page.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "mdn/eval/keypoint_metrics.hpp"
#include "mdn/feet/contacts.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/util/runs.hpp"
#include "mdn/util/install_paths.hpp"
#include "mdn/viz/figure_geometry.hpp"
#include "mdn/viz/plot.hpp"
#include "mdn/viz/report.hpp"

#ifndef MDN_VIEWER_BUNDLE
#define MDN_VIEWER_BUNDLE ""
#endif

namespace mdn {

namespace {

struct ShownContacts {
  int point = 0;  // figure point: a joint, or num_joints + End Site
  std::string name;
  std::vector<std::uint8_t> on;  // per frame
};

// A clip as the viewer shows it, worked out once whatever frame step the budget then picks.
struct Shown {
  FigureFrames frames;
  std::vector<Eigen::Vector3f> display;  // frame-major, points per frame, display axes and unit
  int points = 0;
  double fps = 30;
  std::vector<std::string> names;
  std::string unit;
  std::vector<ShownContacts> contacts;
};

const char* side_name(Side s) { return s == Side::Left ? "L" : s == Side::Right ? "R" : "C"; }

Shown shown_of(const Clip& clip) {
  Shown s;
  Eigen::Vector3d right, up;
  double unit = 1;
  if (clip.kind() == ClipKind::Rotations) {
    const Motion& m = clip.motion();
    s.frames = figure_frames(m, 0, m.num_frames());
    view_axes(m, "front", right, up);
    unit = m.skeleton().unit_mm() > 0 ? m.skeleton().unit_mm() : 1.0;
    s.unit = m.skeleton().unit_mm() > 0 ? "mm" : "units";
    for (int j = 0; j < m.num_joints(); ++j) s.names.push_back(m.skeleton().joint(j).name);
    for (const auto& e : m.skeleton().end_sites()) s.names.push_back(m.skeleton().joint(e.parent).name + " end");
    const FootRig rig = find_foot_rig(m.skeleton());
    if (!rig.empty() && m.num_frames() > 2) {
      const FootContacts fc = detect_contacts(m, rig);
      for (int p = 0; p < fc.points(); ++p) {
        const FootPoint& fp = rig.points[p];
        s.contacts.push_back({fp.joint >= 0 ? fp.joint : m.num_joints() + fp.end_site, fp.name, fc.on[p]});
      }
    }
  } else {
    const Keypoints& k = clip.keypoints();
    s.frames = figure_frames(k, 0, k.num_frames());
    view_axes(k, "front", right, up);
    unit = keypoint_unit(k);
    s.unit = k.dims() == 2 ? "px" : unit == 1000 ? "mm" : "units";
    s.names = k.layout().point_names();
    const FootRig rig = k.dims() == 3 ? find_foot_rig(k.layout()) : FootRig();
    if (!rig.empty() && k.num_frames() > 2) {
      const FootContacts fc = detect_contacts(k, rig, keypoint_unit_mm(k, rig));
      for (int p = 0; p < fc.points(); ++p) s.contacts.push_back({rig.points[p].joint, rig.points[p].name, fc.on[p]});
    }
  }
  s.fps = clip.fps();
  const Eigen::Vector3d depth = right.cross(up);
  s.points = s.frames.points.empty() ? static_cast<int>(s.names.size()) : static_cast<int>(s.frames.points[0].size());
  s.display.reserve(s.frames.points.size() * s.points);
  for (const auto& frame : s.frames.points)
    for (const Vec3& p : frame) s.display.emplace_back(Eigen::Vector3f(p.dot(right) * unit, p.dot(up) * unit, p.dot(depth) * unit));
  return s;
}

std::string deflate(const std::string& raw) {
  uLongf n = compressBound(raw.size());
  std::string out(n, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &n, reinterpret_cast<const Bytef*>(raw.data()), raw.size(), 9) != Z_OK)
    throw std::runtime_error("zlib could not compress the viewer's positions");
  out.resize(n);
  return out;
}

template <class T>
std::vector<T> every(const std::vector<T>& v, int k) {
  std::vector<T> out;
  for (size_t i = 0; i < v.size(); i += k) out.push_back(v[i]);
  return out;
}

nlohmann::json runs_json(const std::vector<std::uint8_t>& flags) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& [b, e] : runs_of(flags)) runs.push_back({b, e});
  return runs;
}

// The quantisation step of a clip: its largest coordinate in int16, or `resolution` if coarser.
float step_of(const Shown& s, const Eigen::Vector3f& centre, float ground, float resolution) {
  float largest = 1;
  for (const auto& p : s.display)
    if (p.allFinite()) largest = std::max(largest, (p - centre + Eigen::Vector3f(0, centre.y() - ground, 0)).cwiseAbs().maxCoeff());
  return std::max(largest / 32000.0f, resolution);
}

nlohmann::json clip_json(const ViewerClip& vc, const Shown& s, const Eigen::Vector3f& centre, float ground, float step, int index, int k) {
  const int all = static_cast<int>(s.frames.points.size()), T = (all + k - 1) / k, P = s.points;
  // Low bytes of every value, then high bytes: the high bytes of small differences deflate to little.
  const size_t half = static_cast<size_t>(T) * P * 3;
  std::string raw(2 * half, '\0');
  nlohmann::json missing = nlohmann::json::array();
  size_t o = 0;
  for (int p = 0; p < P; ++p) {
    std::vector<std::uint8_t> gone(T);
    for (int t = 0; t < T; ++t) gone[t] = !s.display[static_cast<size_t>(t) * k * P + p].allFinite();
    for (const auto& [b, e] : runs_of(gone)) missing.push_back({p, b, e});
    for (int c = 0; c < 3; ++c) {
      std::int16_t prev = 0;
      for (int t = 0; t < T; ++t, ++o) {
        const Eigen::Vector3f& v = s.display[static_cast<size_t>(t) * k * P + p];
        std::int16_t q = prev;  // a missing point repeats the last value: a zero difference
        if (v.allFinite()) {
          const float rel = c == 1 ? v.y() - ground : v[c] - centre[c];
          q = static_cast<std::int16_t>(std::lround(std::clamp(rel / step, -32767.0f, 32767.0f)));
        }
        const auto d = static_cast<std::uint16_t>(static_cast<std::uint16_t>(q) - static_cast<std::uint16_t>(prev));
        raw[o] = static_cast<char>(d & 0xff);
        raw[half + o] = static_cast<char>(d >> 8);
        prev = q;
      }
    }
  }
  nlohmann::json bones = nlohmann::json::array(), bone_side = nlohmann::json::array();
  for (size_t b = 0; b < s.frames.bones.size(); ++b) {
    bones.push_back({s.frames.bones[b].first, s.frames.bones[b].second});
    bone_side.push_back(side_name(s.frames.bone_side[b]));
  }
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, values] : vc.metrics) {
    nlohmann::json v = nlohmann::json::array();
    for (double x : every(values, k)) v.push_back(std::isfinite(x) ? nlohmann::json(std::round(x * 100) / 100) : nlohmann::json(nullptr));
    metrics[name] = v;
  }
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& c : s.contacts) contacts.push_back({{"point", c.point}, {"name", c.name}, {"runs", runs_json(every(c.on, k))}});
  const auto& colours = series_colours();
  return {{"label", vc.label},
          {"frames", T},
          {"fps", s.fps / k},
          {"frame_step", k},
          {"names", s.names},
          {"bones", bones},
          {"bone_side", bone_side},
          {"colour", colours[index % colours.size()]},
          {"scale", step},
          {"positions", base64(deflate(raw))},
          {"missing", missing},
          {"metrics", metrics},
          {"contacts", contacts}};
}

}  // namespace

std::string viewer_script_path() {
  const char* env = std::getenv("MDN_VIEWER_JS");
  if (env && *env) return env;
  const std::string installed = installed_data_dir("viewer");
  return installed.empty() ? MDN_VIEWER_BUNDLE : installed + "/viewer.js";
}

bool viewer_available() {
  std::error_code ec;
  const std::string p = viewer_script_path();
  return !p.empty() && std::filesystem::is_regular_file(p, ec);
}

std::string viewer_scene_json(const ViewerScene& scene) {
  if (scene.clips.empty()) throw std::invalid_argument("the viewer needs at least one clip");
  std::vector<Shown> shown;
  for (const auto& c : scene.clips) shown.push_back(shown_of(c.clip));
  // Centre and ground from the first clip: its mean seen point, its lowest point (1st percentile of
  // the per-frame minimum height, so that one stray point does not sink the floor).
  const Shown& first = shown[0];
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  long n = 0;
  std::vector<float> lows;
  float height = 0;
  for (size_t t = 0; t < first.frames.points.size(); ++t) {
    float low = std::numeric_limits<float>::infinity(), high = -low;
    for (int p = 0; p < first.points; ++p) {
      const Eigen::Vector3f& v = first.display[t * first.points + p];
      if (!v.allFinite()) continue;
      sum += v.cast<double>(), ++n, low = std::min(low, v.y()), high = std::max(high, v.y());
    }
    if (std::isfinite(low)) lows.push_back(low), height = std::max(height, high - low);
  }
  const Eigen::Vector3f centre = n ? Eigen::Vector3f((sum / n).cast<float>()) : Eigen::Vector3f::Zero();
  float ground = 0;
  if (!lows.empty()) {
    std::sort(lows.begin(), lows.end());
    ground = lows[static_cast<size_t>(0.01 * (lows.size() - 1))];
  }
  const bool two_d = scene.clips[0].clip.kind() == ClipKind::Keypoints && scene.clips[0].clip.keypoints().dims() == 2;
  int longest = 1;
  for (const auto& c : scene.clips) longest = std::max(longest, c.clip.num_frames());
  std::string text;
  std::vector<float> steps;
  for (const Shown& s : shown) steps.push_back(step_of(s, centre, ground, height / 2000));
  // Every k-th frame, the smallest k whose scene fits the budget; the size falls about as 1/k, so
  // after the first try k starts from that estimate.
  for (int k = 1;;) {
    nlohmann::json clips = nlohmann::json::array();
    for (size_t i = 0; i < scene.clips.size(); ++i) clips.push_back(clip_json(scene.clips[i], shown[i], centre, ground, steps[i], static_cast<int>(i), k));
    text = nlohmann::json({{"version", 1}, {"dims", two_d ? 2 : 3}, {"unit", first.unit}, {"ground", 0.0}, {"reference", scene.reference}, {"clips", clips}}).dump();
    if (text.size() <= scene.max_bytes || k >= longest) break;
    k = std::max(k + 1, std::min(longest, static_cast<int>(k * text.size() / scene.max_bytes)));
  }
  // "</" cannot appear inside the <script> element that holds the JSON.
  for (size_t p = 0; (p = text.find("</", p)) != std::string::npos; p += 2) text.replace(p, 2, "<\\/");
  return text;
}

void require_viewer() {
  if (!viewer_available())
    throw std::runtime_error("the 3D viewer's script " + viewer_script_path() +
                             " is not there: run scripts/setup.sh (it installs the npm packages) and build again, or set MDN_VIEWER_JS");
}

std::string viewer_html(const ViewerScene& scene) {
  require_viewer();
  std::string script = read_file(viewer_script_path(), 64ull << 20);
  for (size_t p = 0; (p = script.find("</script", p)) != std::string::npos; p += 2) script.replace(p, 2, "<\\/");
  return "<div id=\"mdn-viewer\"></div><script type=\"application/json\" id=\"mdn-viewer-data\">" + viewer_scene_json(scene) + "</script><script>" +
         script + "</script>";
}

std::string viewer_section_html(const ViewerScene& scene, const std::string& intro, std::vector<std::string>* warnings) {
  std::string html = "<h2>3D viewer</h2>";
  if (!viewer_available()) {
    const std::string why = "3D viewer left out: its script " + viewer_script_path() + " was not built (run scripts/setup.sh)";
    if (warnings) warnings->push_back(why);
    return html + "<p>" + html_escape(why) + ".</p>";
  }
  return html + "<p>Drag to turn, wheel to zoom, right-drag to pan; space plays, arrows step." + (intro.empty() ? "" : " " + html_escape(intro)) + "</p>" +
         viewer_html(scene);
}

void write_viewer_page(const std::string& path, const std::string& title, const ViewerScene& scene) {
  std::string about = "<ul>";
  for (const auto& c : scene.clips) about += "<li>" + html_escape(c.label) + ": " + html_escape(c.clip.description().summary()) + fmt::format(", {} frames</li>", c.clip.num_frames());
  about += "</ul>";
  const std::string html = "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>" + html_escape(title) +
                           "</title><style>body{font-family:sans-serif;max-width:1400px;margin:1em auto;color:#222}</style></head><body><h1>" +
                           html_escape(title) + "</h1>" + about + viewer_html(scene) + "</body></html>\n";
  write_file_atomically(path, html);
}

}  // namespace mdn
