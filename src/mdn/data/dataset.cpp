#include "mdn/data/dataset.hpp"

#include <algorithm>
#include <filesystem>
#include <random>
#include <set>

#include "mdn/core/motion_analysis.hpp"
#include "mdn/io/reference_pose.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/motion_file.hpp"

namespace mdn {

namespace fs = std::filesystem;

std::string split_name(Split s) {
  switch (s) {
    case Split::Train: return "train";
    case Split::Validation: return "validation";
    default: return "test";
  }
}

SplitSpec bandai_split() {
  SplitSpec s;
  s.test = {"angry", "old", "proud"};
  s.validation = {"happy", "tired"};
  s.train = {"active", "childish", "chimpira", "feminine", "giant", "masculinity", "musical", "normal", "not-confident", "sad"};
  return s;
}

std::string bandai_style(const std::string& path) {
  const std::string stem = fs::path(path).stem().string();
  std::vector<std::string> parts;
  for (size_t p = 0;;) {
    const size_t q = stem.find('_', p);
    parts.push_back(stem.substr(p, q == std::string::npos ? std::string::npos : q - p));
    if (q == std::string::npos) break;
    p = q + 1;
  }
  if (parts.size() != 4 || parts[0].rfind("dataset-", 0) != 0 || parts[3].empty() || parts[2].empty()) return {};
  if (!std::all_of(parts[3].begin(), parts[3].end(), [](unsigned char c) { return std::isdigit(c); })) return {};
  return parts[2];
}

std::string subject_of(const std::string& path) {
  const std::string style = bandai_style(path);
  if (!style.empty()) return style;
  const fs::path p(path);
  const std::string stem = p.stem().string();
  const auto us = stem.find('_');
  if (us != std::string::npos && us > 0) return stem.substr(0, us);
  return p.parent_path().filename().string();
}

std::vector<ClipRef> scan_clips(const std::string& folder, const SplitSpec* given) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) throw InputError(folder, "no such folder");
  std::vector<ClipRef> out;
  if (fs::is_regular_file(folder, ec)) {
    out.push_back({folder, subject_of(folder), Split::Test});
    return out;
  }
  for (auto it = fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    if (!it->is_regular_file()) continue;
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".bvh" && ext != ".npz") continue;
    out.push_back({it->path().string(), subject_of(it->path().string()), Split::Train});
  }
  if (out.empty()) throw InputError(folder, "holds no .bvh or .npz clips");
  std::sort(out.begin(), out.end(), [](const ClipRef& a, const ClipRef& b) { return a.path < b.path; });
  const bool bandai = std::all_of(out.begin(), out.end(), [](const ClipRef& c) { return !bandai_style(c.path).empty(); });
  const SplitSpec spec = given ? *given : bandai ? bandai_split() : SplitSpec{};
  auto in = [](const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); };
  bool any_known = false;
  for (auto& c : out) {
    if (in(spec.validation, c.subject)) {
      c.split = Split::Validation;
      any_known = true;
    } else if (in(spec.test, c.subject)) {
      c.split = Split::Test;
      any_known = true;
    } else if (in(spec.train, c.subject)) {
      any_known = true;
    }
  }
  if (!any_known) {
    std::set<std::string> subjects;
    for (auto& c : out) subjects.insert(c.subject);
    std::vector<std::string> sorted(subjects.begin(), subjects.end());
    const bool by_clip = sorted.size() < 3;
    for (size_t i = 0; i < out.size(); ++i) {
      size_t k = by_clip ? i : static_cast<size_t>(std::find(sorted.begin(), sorted.end(), out[i].subject) - sorted.begin());
      out[i].split = k % 10 == 1 ? Split::Validation : k % 10 == 2 ? Split::Test : Split::Train;
    }
  } else {
    // Clips of subjects the spec does not name stay out of every split.
    out.erase(std::remove_if(out.begin(), out.end(),
                             [&](const ClipRef& c) { return !in(spec.train, c.subject) && !in(spec.validation, c.subject) && !in(spec.test, c.subject); }),
              out.end());
  }
  return out;
}

Motion prepare_motion(const Motion& raw, const DatasetOptions& options) {
  const int skip = options.drop_tpose ? frames_before_take(raw) : 0;
  Motion m = skip > 0 ? raw.slice(skip, raw.num_frames()) : raw;
  if (!same_fps(m.fps(), options.fps)) m = resample(m, options.fps);
  return m;
}

std::vector<DatasetClip> load_clips(const std::vector<ClipRef>& refs, const DatasetOptions& options,
                             const std::function<void(int, int)>& progress) {
  std::vector<DatasetClip> clips;
  clips.reserve(refs.size());
  MotionReadOptions ro;
  ro.keep_text = false;
  ro.smpl_model = options.smpl_model;
  for (size_t i = 0; i < refs.size(); ++i) {
    Motion raw = read_motion(refs[i].path, ro);
    clips.push_back({refs[i], prepare_motion(raw, options)});
    clips.back().motion.drop_source();
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(refs.size()));
  }
  return clips;
}

std::vector<int> select_moving_joints(const std::vector<DatasetClip>& clips, double tol) {
  if (clips.empty()) return {};
  const Skeleton& sk = clips[0].motion.skeleton();
  std::vector<bool> moves(sk.num_joints(), false);
  for (const auto& c : clips)
    for (int j : animated_joints(c.motion, 0, -1, tol)) moves[j] = true;
  std::vector<int> out;
  const int root = motion_root(clips[0].motion);
  for (int j = root + 1; j < sk.num_joints(); ++j)
    if (moves[j] && sk.has_full_rotation(j)) out.push_back(j);
  return out;
}

std::vector<WindowRef> sliding_windows(const std::vector<int>& lengths, int T, int stride) {
  std::vector<WindowRef> out;
  for (size_t c = 0; c < lengths.size(); ++c)
    for (int s = 0; s + T <= lengths[c]; s += stride) out.push_back({static_cast<int>(c), s});
  return out;
}

std::vector<WindowRef> draw_windows(const std::vector<int>& lengths, int T, int count, unsigned long long seed) {
  std::vector<int> eligible;
  for (size_t c = 0; c < lengths.size(); ++c)
    if (lengths[c] >= T) eligible.push_back(static_cast<int>(c));
  std::vector<WindowRef> out;
  if (eligible.empty()) return out;
  std::mt19937_64 rng(seed);
  for (int i = 0; i < count; ++i) {
    const int c = eligible[std::uniform_int_distribution<size_t>(0, eligible.size() - 1)(rng)];
    const int s = std::uniform_int_distribution<int>(0, lengths[c] - T)(rng);
    out.push_back({c, s});
  }
  return out;
}

}  // namespace mdn
