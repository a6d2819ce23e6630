#include "mdn/io/keypoint_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mdn/core/keypoint_layouts.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"

namespace fs = std::filesystem;

namespace mdn {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kNpzKeys[] = {"keypoints3d", "keypoints2d", "keypoints", "joints3d", "joints2d", "kps", "poses_3d", "positions"};

bool ends_with(const std::string& s, const std::string& e) { return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0; }

}  // namespace

std::shared_ptr<const KeypointLayout> layout_named(const std::string& name, int dims, const std::string& file) {
  auto l = named_layout(name, dims);
  if (!l) {
    std::string known;
    for (const auto& n : layout_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError(file, "unknown layout '" + name + "' (known: " + known + ")");
  }
  return l;
}

std::shared_ptr<const KeypointLayout> resolve_layout(const std::string& name, int points, int dims, const std::string& file) {
  if (!name.empty()) {
    auto l = layout_named(name, dims, file);
    if (l->num_points() != points)
      throw InputError(file, fmt::format("has {} points per frame, layout {} has {}", points, l->name(), l->num_points()));
    return l;
  }
  const auto candidates = layouts_with_points(points);
  if (candidates.size() == 1) return named_layout(candidates[0], dims);
  if (candidates.size() > 1) {
    std::string c;
    for (const auto& n : candidates) c += (c.empty() ? "" : " or ") + n;
    throw InputError(file, fmt::format("{} points per frame fit several layouts: give --layout {}", points, c));
  }
  std::vector<std::string> names;
  for (int k = 0; k < points; ++k) names.push_back("p" + std::to_string(k));
  return std::make_shared<const KeypointLayout>("custom", names, dims);
}

namespace {

// Fills the clip from raw values (frames x points x d, d = dims + has_conf).
void fill_clip(KeypointFile& kf, int frames, int points, int dims, bool conf, double fps, const KeypointReadOptions& o) {
  kf.clip = Keypoints(resolve_layout(o.layout, points, dims, kf.path), fps, frames, conf);
  const int d = dims + (conf ? 1 : 0);
  for (int f = 0; f < frames; ++f)
    for (int k = 0; k < points; ++k) {
      const double* v = kf.raw.data() + (static_cast<size_t>(f) * points + k) * d;
      // OpenPose marks an undetected coordinate 0 (sometimes with a confidence above 0).
      const bool zero = kf.format == KeypointFormat::OpenPose && std::any_of(v, v + dims, [](double x) { return x == 0.0; });
      const bool missing = zero || (conf && (!(v[dims] > 0))) || std::any_of(v, v + dims, [](double x) { return !std::isfinite(x); });
      double* p = kf.clip.point(f, k);
      for (int c = 0; c < dims; ++c) p[c] = missing ? kNaN : v[c];
      if (conf) kf.clip.set_confidence(f, k, std::isfinite(v[dims]) ? v[dims] : 0.0);
    }
}

double rate_or_default(double given, double from_file, KeypointFile& kf) {
  if (given > 0) return given;
  if (from_file > 0) return from_file;
  kf.warnings.push_back(kf.path + ": no frame rate in the file; 30 fps assumed (give --fps)");
  return 30.0;
}

void from_array(KeypointFile& kf, const NpyArray& a, const std::string& member, double file_fps, const KeypointReadOptions& o) {
  if (a.is_string() || a.shape.size() != 3)
    throw InputError(kf.path, fmt::format("{}: expected a (frames, points, 2-4) array of numbers, found {} dimensions", member, a.shape.size()));
  const int frames = static_cast<int>(a.shape[0]), points = static_cast<int>(a.shape[1]), d = static_cast<int>(a.shape[2]);
  if (points < 1 || d < 2 || d > 4) throw InputError(kf.path, fmt::format("{}: shape ({}, {}, {}): the last axis must hold 2 to 4 values", member, frames, points, d));
  int dims = d == 4 ? 3 : d;
  if (d == 3 && (o.dims == 2 || ends_with(member, "2d"))) dims = 2;
  if (o.dims && o.dims != dims && !(d == 3 && o.dims == 3)) throw InputError(kf.path, fmt::format("{}: a last axis of {} cannot hold {}D points", member, d, o.dims));
  kf.raw = a.numbers;
  kf.raw_d = d;
  kf.confidence_column = d > dims;
  fill_clip(kf, frames, points, dims, kf.confidence_column, rate_or_default(o.fps, file_fps, kf), o);
  bool any = false;
  for (int f = 0; f < frames && !any; ++f)
    for (int k = 0; k < points && !any; ++k) any = !kf.clip.missing(f, k);
  if (frames > 0 && !any) throw InputError(kf.path, member + ": every point of every frame is missing (NaN or confidence 0)");
}

// OpenPose: the person to follow in each frame. A point is seen where its confidence is above 0
// and neither coordinate is 0 (OpenPose's "not detected").
bool seen_point(const std::vector<double>& p, int k) { return p[3 * k + 2] > 0 && p[3 * k] != 0 && p[3 * k + 1] != 0; }

std::vector<int> follow(const std::vector<std::vector<std::vector<double>>>& people, int points) {
  std::vector<int> chosen(people.size(), -1);
  std::vector<double> last;  // the followed person's last seen x, y per point (NaN unseen)
  for (size_t f = 0; f < people.size(); ++f) {
    if (people[f].empty()) continue;
    int best = -1;
    if (last.empty()) {
      double top = -1;
      for (size_t i = 0; i < people[f].size(); ++i) {
        double s = 0;
        for (int k = 0; k < points; ++k) s += people[f][i][3 * k + 2];
        if (s > top) top = s, best = static_cast<int>(i);
      }
    } else {
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (int k = 0; k < points; ++k)
        if (std::isfinite(last[2 * k]))
          for (int c = 0; c < 2; ++c) lo[c] = std::min(lo[c], last[2 * k + c]), hi[c] = std::max(hi[c], last[2 * k + c]);
      const double gate = std::max(hi[0] - lo[0], hi[1] - lo[1]);
      double nearest = 1e300;
      for (size_t i = 0; i < people[f].size(); ++i) {
        double s = 0;
        int n = 0;
        for (int k = 0; k < points; ++k)
          if (seen_point(people[f][i], k) && std::isfinite(last[2 * k])) s += std::hypot(people[f][i][3 * k] - last[2 * k], people[f][i][3 * k + 1] - last[2 * k + 1]), ++n;
        if (n > 0 && s / n < nearest) nearest = s / n, best = static_cast<int>(i);
      }
      if (best >= 0 && gate > 0 && nearest > gate) best = -1;
    }
    chosen[f] = best;
    if (best < 0) continue;
    if (last.empty()) last.assign(2 * points, kNaN);
    for (int k = 0; k < points; ++k)
      if (seen_point(people[f][best], k)) last[2 * k] = people[f][best][3 * k], last[2 * k + 1] = people[f][best][3 * k + 1];
  }
  return chosen;
}

void read_openpose(KeypointFile& kf, const KeypointReadOptions& o) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(kf.path))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(kf.path, "no .json file in this folder (OpenPose writes one per frame)");
  int points = -1;
  std::vector<std::vector<std::vector<double>>> people(files.size());
  for (size_t f = 0; f < files.size(); ++f) {
    const std::string file = (fs::path(kf.path) / files[f]).string();
    std::string text = read_file(file, o.limits.max_file_bytes);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {  // syntax, or a number out of range
      throw InputError(file, std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object() || !j.contains("people") || !j["people"].is_array()) throw InputError(file, "no \"people\" array (not an OpenPose frame)");
    for (const auto& p : j["people"]) {
      if (!p.is_object() || !p.contains("pose_keypoints_2d") || !p["pose_keypoints_2d"].is_array())
        throw InputError(file, "a person without a \"pose_keypoints_2d\" array");
      const auto& a = p["pose_keypoints_2d"];
      if (a.empty()) continue;  // OpenPose writes [] for a person without body keypoints
      if (a.size() % 3) throw InputError(file, fmt::format("pose_keypoints_2d holds {} values, not x, y, c triples", a.size()));
      const int n = static_cast<int>(a.size() / 3);
      if (points < 0) points = n;
      if (n != points) throw InputError(file, fmt::format("a person with {} keypoints, earlier frames have {}", n, points));
      std::vector<double> v;
      for (const auto& x : a) {
        if (!x.is_number()) throw InputError(file, "pose_keypoints_2d holds a value that is not a number");
        v.push_back(x.get<double>());
      }
      people[f].push_back(v);
    }
    kf.frame_texts.push_back(std::move(text));
  }
  if (points < 0) throw InputError(kf.path, "no frame holds a person");
  kf.frame_files = files;
  kf.person = follow(people, points);
  const int frames = static_cast<int>(files.size());
  kf.raw.assign(static_cast<size_t>(frames) * points * 3, 0.0);
  for (int f = 0; f < frames; ++f)
    if (kf.person[f] >= 0) std::copy(people[f][kf.person[f]].begin(), people[f][kf.person[f]].end(), kf.raw.begin() + static_cast<long>(f) * points * 3);
  kf.raw_d = 3;
  kf.confidence_column = true;
  const int missing = static_cast<int>(std::count(kf.person.begin(), kf.person.end(), -1));
  if (missing) kf.warnings.push_back(fmt::format("{}: {} of {} frames have no followed person: their points are missing", kf.path, missing, frames));
  fill_clip(kf, frames, points, 2, true, rate_or_default(o.fps, 0, kf), o);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(line);
  while (std::getline(in, cur, ',')) {
    while (!cur.empty() && (cur.back() == '\r' || cur.back() == ' ')) cur.pop_back();
    while (!cur.empty() && cur.front() == ' ') cur.erase(cur.begin());
    out.push_back(cur);
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

void read_csv(KeypointFile& kf, const KeypointReadOptions& o) {
  const std::string text = read_file(kf.path, o.limits.max_file_bytes);
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(kf.path, "empty file (expected a header row)");
  kf.csv_header = split_csv(line);
  const std::vector<std::string>& h = kf.csv_header;
  size_t first = 0;
  if (!h.empty() && (h[0] == "frame" || h[0] == "time")) first = 1;
  // Per point: the columns' suffixes in order, x y [z] [c].
  std::vector<std::string> names;
  int dims = 0;
  bool conf = false;
  size_t c = first;
  while (c < h.size()) {
    if (!ends_with(h[c], "_x")) throw InputError(kf.path, 1, "column '" + h[c] + "': expected NAME_x (columns NAME_x, NAME_y, [NAME_z], [NAME_c] per point)");
    const std::string base = h[c].substr(0, h[c].size() - 2);
    size_t n = 1;
    while (c + n < h.size() && h[c + n].rfind(base + "_", 0) == 0 && !ends_with(h[c + n], "_x")) ++n;
    const bool has_z = n >= 3 && h[c + 2] == base + "_z";
    const bool has_c = (n == 3 && !has_z) || n == 4;
    if (n < 2 || h[c + 1] != base + "_y" || n > 4) throw InputError(kf.path, 1, "point '" + base + "': expected " + base + "_x, " + base + "_y, [_z], [_c]");
    const int pd = has_z ? 3 : 2;
    if (names.empty()) dims = pd, conf = has_c;
    if (pd != dims || has_c != conf) throw InputError(kf.path, 1, "point '" + base + "' has other columns than the first point");
    names.push_back(base);
    c += n;
  }
  if (names.empty()) throw InputError(kf.path, 1, "no point columns");
  const int d = dims + (conf ? 1 : 0), points = static_cast<int>(names.size());
  long lineno = 1;
  int frames = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    const auto cells = split_csv(line);
    if (cells.size() != h.size()) throw InputError(kf.path, lineno, fmt::format("{} values, the header has {}", cells.size(), h.size()));
    for (size_t i = first; i < cells.size(); ++i) {
      double v;
      if (cells[i].empty() || cells[i] == "nan" || cells[i] == "NaN") {
        v = kNaN;
      } else {
        try {
          size_t used = 0;
          v = std::stod(cells[i], &used);
          if (used != cells[i].size()) throw std::invalid_argument("trailing");
        } catch (const std::exception&) {
          throw InputError(kf.path, lineno, "'" + cells[i] + "' is not a number");
        }
      }
      kf.raw.push_back(v);
    }
    ++frames;
  }
  kf.raw_d = d;
  kf.confidence_column = conf;
  KeypointReadOptions named = o;
  fill_clip(kf, frames, points, dims, conf, rate_or_default(o.fps, 0, kf), named);
  if (kf.clip.layout().name() == "custom") {  // the header names the points
    kf.clip = Keypoints(std::make_shared<const KeypointLayout>("custom", names, dims), kf.clip.fps(), frames, conf);
    fill_clip(kf, frames, points, dims, conf, kf.clip.fps(), KeypointReadOptions{"", "", 0, kf.clip.fps(), o.limits});
  }
}

double npz_rate(const Npz& z) {
  for (const char* k : {"fps", "mocap_framerate", "frame_rate"}) {
    const auto it = z.find(k);
    if (it != z.end() && !it->second.is_string() && it->second.size() == 1) return it->second.numbers[0];
  }
  return 0;
}

// The values to write for point k of frame f (d per point, as `like` holds them).
void point_values(const Keypoints& clip, const KeypointFile& like, int f, int k, double* out) {
  const int P = clip.num_points(), D = clip.dims(), d = like.raw_d;
  const double* raw = like.raw.data() + (static_cast<size_t>(f) * P + k) * d;
  std::copy(raw, raw + d, out);
  if (like.clip.missing(f, k) && clip.missing(f, k)) return;  // missing as read: written as read
  if (clip.missing(f, k)) {  // missing in the clip written (a noise model's missed detection)
    const double none = like.format == KeypointFormat::OpenPose ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    std::fill(out, out + D, none);
    if (d > D) out[D] = 0;
    return;
  }
  for (int c = 0; c < D; ++c) out[c] = clip.point(f, k)[c];
}

std::string number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "nan"; }

void write_openpose(const Keypoints& clip, const KeypointFile& like, const std::string& path) {
  if (fs::exists(path) && !(fs::is_directory(path) && fs::is_empty(path))) throw InputError(path, "exists: OpenPose output goes to a new or empty folder");
  const std::string tmp = path + ".mdn-tmp";
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  try {
    const int P = clip.num_points();
    for (size_t f = 0; f < like.frame_files.size(); ++f) {
      nlohmann::ordered_json j = nlohmann::ordered_json::parse(like.frame_texts[f]);
      if (like.person[f] >= 0) {
        int seen = -1;
        for (auto& p : j["people"]) {
          if (p["pose_keypoints_2d"].empty()) continue;
          if (++seen != like.person[f]) continue;
          nlohmann::ordered_json a = nlohmann::ordered_json::array();
          for (int k = 0; k < P; ++k) {
            double v[3];
            point_values(clip, like, static_cast<int>(f), k, v);
            for (double x : v) a.push_back(x);
          }
          p["pose_keypoints_2d"] = a;
        }
      }
      write_file_atomically((fs::path(tmp) / like.frame_files[f]).string(), j.dump());
    }
    if (fs::exists(path)) fs::remove(path);
    fs::rename(tmp, path);
  } catch (...) {
    fs::remove_all(tmp);
    throw;
  }
}

}  // namespace

KeypointFormat keypoint_format_of(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (fs::is_directory(path) || ends_with(path, "/") || ext.empty()) return KeypointFormat::OpenPose;
  if (ext == ".npy") return KeypointFormat::Npy;
  if (ext == ".npz") return KeypointFormat::Npz;
  if (ext == ".csv") return KeypointFormat::Csv;
  throw InputError(path, "not a keypoint file (.npy, .npz, .csv or a folder of OpenPose JSON)");
}

bool is_keypoint_path(const std::string& path) {
  if (fs::is_directory(path) || ends_with(path, "/")) return true;
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".npy" || ext == ".csv") return true;
  if (ext != ".npz" || !fs::exists(path)) return false;
  try {
    const Npz z = read_npz(path);
    if (z.count("poses")) return false;
    for (const char* k : kNpzKeys)
      if (z.count(k)) return true;
    return false;
  } catch (const InputError&) {
    return false;
  }
}

KeypointFile read_keypoints(const std::string& path, const KeypointReadOptions& o) {
  KeypointFile kf;
  kf.path = path;
  if (!fs::exists(path)) throw InputError(path, "no such file or folder");
  kf.format = keypoint_format_of(path);
  try {
    switch (kf.format) {
      case KeypointFormat::OpenPose:
        read_openpose(kf, o);
        break;
      case KeypointFormat::Npy: {
        const NpyArray a = parse_npy(read_file(path, o.limits.max_file_bytes), path, o.limits);
        from_array(kf, a, "array", 0, o);
        break;
      }
      case KeypointFormat::Npz: {
        kf.npz = read_npz(path, o.limits);
        std::string key = o.key;
        if (key.empty())
          for (const char* k : kNpzKeys)
            if (kf.npz.count(k)) {
              key = k;
              break;
            }
        if (key.empty()) throw InputError(path, "no keypoint member (keypoints3d, keypoints2d, keypoints, ...): name it with --key");
        if (!kf.npz.count(key)) throw InputError(path, "has no member '" + key + "'");
        kf.key = key;
        from_array(kf, kf.npz.at(key), key, npz_rate(kf.npz), o);
        break;
      }
      case KeypointFormat::Csv:
        read_csv(kf, o);
        break;
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(path, e.what());
  }
  return kf;
}

KeypointFile parse_keypoint_npy(std::string_view bytes, const std::string& name, const KeypointReadOptions& o) {
  KeypointFile kf;
  kf.path = name;
  kf.format = KeypointFormat::Npy;
  try {
    from_array(kf, parse_npy(bytes, name, o.limits), "array", 0, o);
  } catch (const std::invalid_argument& e) {
    throw InputError(name, e.what());
  }
  return kf;
}

KeypointFile keypoint_file_of(const Keypoints& clip, KeypointFormat format) {
  if (format == KeypointFormat::OpenPose) throw std::invalid_argument("keypoint_file_of: OpenPose folders are written only from OpenPose input");
  KeypointFile kf;
  kf.clip = clip;
  kf.format = format;
  kf.confidence_column = clip.has_confidence();
  const int D = clip.dims();
  kf.raw_d = D + (kf.confidence_column ? 1 : 0);
  const size_t points = static_cast<size_t>(clip.num_frames()) * clip.num_points();
  kf.raw.resize(points * kf.raw_d);
  for (size_t p = 0; p < points; ++p) {
    std::copy(clip.data() + p * D, clip.data() + (p + 1) * D, kf.raw.data() + p * kf.raw_d);
    if (kf.confidence_column) kf.raw[p * kf.raw_d + D] = clip.confidence_data()[p];
  }
  return kf;
}

void write_keypoints(const Keypoints& clip, const KeypointFile& like, const std::string& path) {
  if (clip.num_frames() != like.clip.num_frames() || clip.num_points() != like.clip.num_points() || clip.dims() != like.clip.dims())
    throw std::invalid_argument("write_keypoints: the clip does not have the frames and points of the file it is written like");
  const KeypointFormat format = keypoint_format_of(path);
  if (format == KeypointFormat::OpenPose) {
    if (like.format != KeypointFormat::OpenPose) throw InputError(path, "OpenPose folders are written only from OpenPose input");
    write_openpose(clip, like, path);
    return;
  }
  const int F = clip.num_frames(), P = clip.num_points();
  const int d = like.raw_d;
  std::vector<double> values(static_cast<size_t>(F) * P * d);
  for (int f = 0; f < F; ++f)
    for (int k = 0; k < P; ++k) point_values(clip, like, f, k, values.data() + (static_cast<size_t>(f) * P + k) * d);
  if (format == KeypointFormat::Csv) {
    std::string s;
    std::vector<std::string> header = like.csv_header;
    const bool frame_col = !header.empty() && (header[0] == "frame" || header[0] == "time");
    if (like.format != KeypointFormat::Csv) {
      header.clear();
      const char* axes[] = {"_x", "_y", "_z"};
      for (const auto& n : clip.layout().point_names()) {
        for (int c = 0; c < clip.dims(); ++c) header.push_back(n + axes[c]);
        if (d > clip.dims()) header.push_back(n + "_c");
      }
    }
    for (size_t i = 0; i < header.size(); ++i) s += (i ? "," : "") + header[i];
    s += "\n";
    for (int f = 0; f < F; ++f) {
      if (frame_col && like.format == KeypointFormat::Csv) s += std::to_string(f) + ",";
      for (int i = 0; i < P * d; ++i) s += (i ? "," : "") + number(values[static_cast<size_t>(f) * P * d + i]);
      s += "\n";
    }
    write_file_atomically(path, s);
    return;
  }
  NpyArray a = NpyArray::from_numbers({F, P, d}, values);
  if (format == KeypointFormat::Npy) {
    write_file_atomically(path, format_npy(a));
    return;
  }
  Npz z = like.format == KeypointFormat::Npz ? like.npz : Npz{};
  z[like.key.empty() ? (clip.dims() == 2 ? "keypoints2d" : "keypoints3d") : like.key] = a;
  if (like.format != KeypointFormat::Npz) z["fps"] = NpyArray::from_numbers({}, {clip.fps()});
  write_npz(path, z);
}

}  // namespace mdn
