#include "mdn/denoise/clip_denoise.hpp"
#include "mdn/core/missing_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "mdn/core/motion_analysis.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/feet/keep_contacts.hpp"
#include "mdn/io/reference_pose.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

namespace {

// Axis-angle tracks of the root's position and orientation, or nothing when the method filters
// only body poses.
void denoise_root(const Method& method, const Motion& noisy, Motion& out, const std::string& name) {
  const int F = noisy.num_frames(), r = motion_root(noisy);
  Track pos(F, 3), quat(F, 4);
  Quat prev = noisy.rotation(0, r);
  for (int f = 0; f < F; ++f) {
    pos.row(f) = noisy.translation(f, r).transpose();
    const Quat q = same_hemisphere(noisy.rotation(f, r), prev);
    quat.row(f) << q.w(), q.x(), q.y(), q.z();
    prev = q;
  }
  TrackInfo info;
  info.fps = noisy.fps();
  info.name = name;
  info.kind = TrackKind::RootPosition;
  const Track fp = method.denoise(pos, info);
  info.kind = TrackKind::RootOrientation;
  const Track fq = method.denoise(quat, info);
  // Only the root's position channels carry its translation; a root without them keeps its offset.
  bool has_position = false;
  for (Channel c : noisy.skeleton().joint(r).channels) has_position = has_position || !is_rotation(c);
  for (int f = 0; f < F; ++f) {
    if (has_position) out.translation(f, r) = fp.row(f).transpose();
    const Quat q(fq(f, 0), fq(f, 1), fq(f, 2), fq(f, 3));
    out.rotation(f, r) = q.norm() > 1e-12 ? q.normalized() : noisy.rotation(f, r);
  }
}

// A fixed-rate method on a clip of another rate. Above the method's rate (ratio r = clip fps /
// method fps of 1.5 or more) the clip is read in k = round(r) phases, phase p sampled at the
// method's rate from input position p r / k on (120 -> 30 fps: frames p, p + 4, ..., exactly), so
// that every input frame is seen; each phase's result is sampled back at the clip's frames and the
// k estimates are averaged (rotations: the normalised sum on one hemisphere). Otherwise one
// resample to the method's rate and back.
Motion denoise_at_rate(const Method& d, const Motion& clip, const std::vector<int>& joints, const ClipDenoiseOptions& o, const std::string& name) {
  const double fps = d.requirements().fps;
  if (fps <= 0 || same_fps(clip.fps(), fps)) return denoise_motion(d, clip, joints, o, name);
  const int F = clip.num_frames(), r = motion_root(clip);
  const double ratio = clip.fps() / fps;
  const int phases = ratio >= 1.5 ? static_cast<int>(std::lround(ratio)) : 1;
  struct Phase {
    Motion back;         // the phase's result sampled at every frame of the clip
    double first, last;  // the clip frames its samples span
  };
  std::vector<Phase> done;
  for (int p = 0; p < phases; ++p) {
    const double first = p * ratio / phases;
    if (F == 0 || first > F - 1) break;
    const int n = static_cast<int>(std::floor((F - 1 - first) / ratio + 1e-9)) + 1;
    const Motion den = denoise_motion(d, sample_frames(clip, first, ratio, n, fps), joints, o, name);
    done.push_back({sample_frames(den, -first / ratio, 1.0 / ratio, F, clip.fps()), first, first + (n - 1) * ratio});
  }
  std::vector<int> changed = joints;
  if (!o.keep_root && std::find(changed.begin(), changed.end(), r) == changed.end()) changed.push_back(r);
  Motion out = clip;
  std::vector<const Motion*> use;
  for (int f = 0; f < F && !done.empty(); ++f) {
    // A frame takes the phases whose samples span it; a frame past them all, every phase (held).
    use.clear();
    for (const Phase& ph : done)
      if (f >= ph.first - 1e-9 && f <= ph.last + 1e-9) use.push_back(&ph.back);
    if (use.empty())
      for (const Phase& ph : done) use.push_back(&ph.back);
    for (int j : changed) {
      const bool moves_root = j == r && !o.keep_root;
      if (use.size() == 1) {
        out.rotation(f, j) = use[0]->rotation(f, j);
        if (moves_root) out.translation(f, j) = use[0]->translation(f, j);
        continue;
      }
      Eigen::Vector4d sum = Eigen::Vector4d::Zero();
      Vec3 position = Vec3::Zero();
      const Quat ref = use[0]->rotation(f, j);
      for (const Motion* b : use) {
        sum += same_hemisphere(b->rotation(f, j), ref).coeffs();
        position += b->translation(f, j);
      }
      out.rotation(f, j) = Quat(sum.normalized());
      if (moves_root) out.translation(f, j) = position / static_cast<double>(use.size());
    }
  }
  return out;
}

template <typename T>
void denoise_keypoints(const Method& method, const T* in, double* out, int frames, const std::shared_ptr<const KeypointLayout>& layout,
                       double fps, bool fill_missing, const std::string& name) {
  if (!layout) throw InputError(name, "keypoints need a layout");
  if (frames < 0) throw InputError(name, "a negative frame count (" + std::to_string(frames) + ")");
  ClipDescription d;
  d.kind = ClipKind::Keypoints;
  d.fps = check_fps(fps);
  d.layout = layout;
  method.requirements().require(d, name);
  const double rate = method.requirements().fps;
  if (rate > 0 && !same_fps(rate, fps))
    throw InputError(name, method.name() + " runs at " + std::to_string(rate) + " fps; keypoint clips are not resampled for it");
  if (frames == 0) return;
  const int P = layout->num_points(), D = layout->dims();
  const Eigen::Index channels = static_cast<Eigen::Index>(P) * D;
  const size_t n = static_cast<size_t>(frames) * channels;
  bool any_missing = false;
  for (size_t i = 0; i < n; ++i) any_missing |= std::isnan(in[i]);
  std::vector<double> work;
  const double* values = nullptr;
  if constexpr (std::is_same_v<T, double>) values = in;  // read in place
  if (any_missing) fill_missing_points(in, work, frames, P, D);
  else if (!values) work.assign(in, in + n);
  if (!work.empty()) values = work.data();
  TrackInfo info;
  info.kind = TrackKind::Coordinates;
  info.fps = fps;
  info.layout = layout;
  info.name = name;
  method.denoise(row_major_view(values, frames, channels), row_major_span(out, frames, channels), info);
  if (fill_missing || !any_missing) return;
  for (size_t p = 0; p < n / D; ++p)
    if (std::any_of(in + p * D, in + (p + 1) * D, [](T v) { return std::isnan(v); }))
      std::fill(out + p * D, out + (p + 1) * D, std::numeric_limits<double>::quiet_NaN());
}

}  // namespace

void denoise_keypoint_array(const Method& method, const double* in, double* out, int frames,
                            const std::shared_ptr<const KeypointLayout>& layout, double fps, bool fill_missing,
                            const std::string& name) {
  denoise_keypoints(method, in, out, frames, layout, fps, fill_missing, name);
}

void denoise_keypoint_array(const Method& method, const float* in, double* out, int frames,
                            const std::shared_ptr<const KeypointLayout>& layout, double fps, bool fill_missing,
                            const std::string& name) {
  denoise_keypoints(method, in, out, frames, layout, fps, fill_missing, name);
}

void denoise_keypoint_array(const Method& method, const double* in, double* out, int frames,
                            const std::shared_ptr<const KeypointLayout>& layout, double fps, const ClipDenoiseOptions& options,
                            const std::string& name) {
  if (!options.keep_contacts) return denoise_keypoint_array(method, in, out, frames, layout, fps, options.fill_missing, name);
  if (!layout) throw InputError(name, "keypoints need a layout");
  if (frames < 0) throw InputError(name, "a negative frame count (" + std::to_string(frames) + ")");
  Keypoints k(layout, check_fps(fps), frames);
  std::copy(in, in + static_cast<size_t>(frames) * layout->num_points() * layout->dims(), k.data());
  const Clip result = denoise_clip(method, Clip(std::move(k)), {}, options, name);
  std::copy(result.keypoints().data(), result.keypoints().data() + static_cast<size_t>(frames) * layout->num_points() * layout->dims(), out);
}

std::vector<int> select_joints(const Method& method, const Motion& clip, const std::vector<std::string>& names, const std::string& clip_name) {
  const std::vector<std::string>& want = names.empty() ? method.requirements().joints : names;
  if (method.requirements().streams() && joints_chosen_by_motion(method, clip, names)) {
    // A stream cannot know which joints will move: it takes every candidate and writes each as
    // read until it moves (ClipDenoiseOptions::joints_by_motion); so does the offline run.
    auto j = candidate_body_joints(clip.skeleton(), motion_root(clip));
    if (j.empty()) throw InputError(clip_name, "no joint below the root has three rotation channels: nothing to denoise");
    return j;
  }
  if (want.empty()) {
    auto j = default_body_joints(clip);
    if (j.empty()) throw InputError(clip_name, "no joint with three rotation channels moves in this clip: nothing to denoise");
    return j;
  }
  std::vector<int> out;
  for (const auto& n : want) {
    const int j = clip.skeleton().find(n);
    if (j < 0) throw InputError(clip_name, "skeleton does not match the model: it has no joint '" + n + "'");
    if (!clip.skeleton().has_full_rotation(j)) throw InputError(clip_name, "joint '" + n + "' has no three rotation channels");
    out.push_back(j);
  }
  return out;
}

Motion denoise_motion(const Method& method, const Motion& noisy, const std::vector<int>& joints, const ClipDenoiseOptions& options,
                      const std::string& clip_name) {
  Motion out = noisy;
  TrackInfo info;
  info.kind = TrackKind::BodyPose;
  info.fps = noisy.fps();
  info.skeleton = noisy.shared_skeleton();
  info.joints = joints;
  info.name = clip_name;
  set_body_pose(out, joints, method.denoise(body_pose(noisy, joints), info));
  if (options.keep_root || noisy.num_frames() == 0 || !method.requirements().any_channels) return out;
  denoise_root(method, noisy, out, clip_name);
  return out;
}

bool joints_chosen_by_motion(const Method& method, const Motion& clip, const std::vector<std::string>& names) {
  return names.empty() && method.requirements().joints.empty() && candidates_need_motion(clip.skeleton());
}

namespace {

// What a stream of lookahead L writes for a joint chosen because it moves: the input on frame t
// until the joint has moved (against the take's first frame) on some frame up to t + L.
void hold_until_moved(Motion& out, const Motion& take, const std::vector<int>& joints, int lookahead) {
  const int F = take.num_frames();
  for (int j : joints) {
    int first = 1;
    while (first < F && !joint_moved(take, first, take, 0, j)) ++first;
    const int held = first < F ? std::min(F, first - lookahead) : F;
    for (int t = 0; t < held; ++t) out.rotation(t, j) = take.rotation(t, j);
  }
}

// The method on the take (the clip without its reference T-pose frame), then the stream's rule
// for moving joints and the pinned feet.
Motion denoise_take(const Method& method, const Motion& take, const std::vector<int>& joints, const ClipDenoiseOptions& options,
                    const std::string& clip_name) {
  Motion out = denoise_at_rate(method, take, joints, options, clip_name);
  if (options.joints_by_motion && method.requirements().streams()) hold_until_moved(out, take, joints, method.requirements().lookahead);
  if (!options.keep_contacts) return out;
  const FootRig rig = legs_to_pin(take.skeleton(), options.feet, clip_name);
  return keep_contacts(out, rig, detect_contacts(take, rig), 0.15, options.contacts_report);
}

}  // namespace

Motion denoise_clip(const Method& method, const Motion& clip, const std::vector<int>& joints, const ClipDenoiseOptions& options,
                    const std::string& clip_name) {
  method.requirements().require(clip.description(), clip_name);
  if (!has_reference_tpose(clip)) return denoise_take(method, clip, joints, options, clip_name);
  const Motion take = clip.slice(1, clip.num_frames());
  const Motion body = denoise_take(method, take, joints, options, clip_name);
  Motion out = clip;
  for (int f = 1; f < clip.num_frames(); ++f)
    for (int j = 0; j < clip.num_joints(); ++j) {
      out.rotation(f, j) = body.rotation(f - 1, j);
      out.translation(f, j) = body.translation(f - 1, j);
    }
  return out;
}

Clip denoise_clip(const Method& method, const Clip& clip, const std::vector<std::string>& joint_names, const ClipDenoiseOptions& options,
                  const std::string& clip_name) {
  method.requirements().require(clip.description(), clip_name);
  if (clip.kind() == ClipKind::Keypoints) {
    const Keypoints& k = clip.keypoints();
    Keypoints out = k;
    if (!options.keep_contacts) {
      denoise_keypoint_array(method, k.data(), out.data(), k.num_frames(), k.shared_layout(), k.fps(), options.fill_missing, clip_name);
      return Clip(std::move(out));
    }
    // The pins work on the whole estimate; points missing in the input are missing again after.
    const FootRig rig = keypoint_legs_to_pin(k.layout(), clip_name);
    denoise_keypoint_array(method, k.data(), out.data(), k.num_frames(), k.shared_layout(), k.fps(), true, clip_name);
    const double unit = keypoint_unit_mm(k, rig);
    out = keep_contacts(out, rig, detect_contacts(k, rig, unit), unit, 0.15, options.contacts_report);
    if (!options.fill_missing)
      for (int f = 0; f < k.num_frames(); ++f)
        for (int p = 0; p < k.num_points(); ++p)
          if (k.missing(f, p)) std::fill(out.point(f, p), out.point(f, p) + k.dims(), std::numeric_limits<double>::quiet_NaN());
    return Clip(std::move(out));
  }
  const Motion& m = clip.motion();
  ClipDenoiseOptions o = options;
  o.joints_by_motion = joints_chosen_by_motion(method, m, joint_names);
  return Clip(denoise_clip(method, m, select_joints(method, m, joint_names, clip_name), o, clip_name));
}

std::vector<int> nonfinite_frames(const Motion& m) {
  std::vector<int> out;
  for (int f = 0; f < m.num_frames(); ++f)
    for (int j = 0; j < m.num_joints(); ++j)
      if (!m.rotation(f, j).coeffs().allFinite() || !m.translation(f, j).allFinite()) {
        out.push_back(f);
        break;
      }
  return out;
}

Motion fill_nonfinite(const Motion& m, const std::string& name) {
  Motion out = m;
  const int F = m.num_frames(), J = m.num_joints();
  for (int j = 0; j < J; ++j) {
    auto bad = [&](int f) { return !m.rotation(f, j).coeffs().allFinite() || !m.translation(f, j).allFinite(); };
    int last_good = -1;
    for (int f = 0; f <= F; ++f) {
      if (f < F && bad(f)) continue;
      if (f - last_good > 1) {
        if (last_good < 0 && f >= F) throw InputError(name, "joint '" + m.skeleton().joint(j).name + "' has no finite frame to fill from");
        for (int g = last_good + 1; g < f; ++g) {
          if (last_good < 0) {
            out.rotation(g, j) = m.rotation(f, j);
            out.translation(g, j) = m.translation(f, j);
          } else if (f >= F) {
            out.rotation(g, j) = m.rotation(last_good, j);
            out.translation(g, j) = m.translation(last_good, j);
          } else {
            const double w = static_cast<double>(g - last_good) / (f - last_good);
            out.rotation(g, j) = slerp(m.rotation(last_good, j), m.rotation(f, j), w);
            out.translation(g, j) = (1 - w) * m.translation(last_good, j) + w * m.translation(f, j);
          }
        }
      }
      last_good = f;
    }
  }
  return out;
}

}  // namespace mdn
