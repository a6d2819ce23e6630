#include "mdn/eval/protocol.hpp"

#include "mdn/denoise/stream_run.hpp"
#include "mdn/io/input_error.hpp"

#include <algorithm>
#include <chrono>
#include <random>
#include <stdexcept>

#include "mdn/feet/foot_pin_stream.hpp"
#include "mdn/feet/keep_contacts.hpp"

namespace mdn {

WindowSet build_window_set(const std::vector<DatasetClip>& clips, const std::vector<int>& joints, const WindowSetSpec& spec) {
  WindowSet set;
  set.spec = spec;
  set.joints = joints;
  if (clips.empty()) throw std::invalid_argument("no clips to draw windows from");
  set.fps = clips.front().motion.fps();
  std::vector<int> lengths;
  for (const auto& c : clips) lengths.push_back(c.motion.num_frames());
  const auto refs = draw_windows(lengths, spec.length, spec.windows, spec.seed);
  if (refs.empty()) throw std::invalid_argument("no clip is long enough for the windows");
  for (size_t i = 0; i < refs.size(); ++i) {
    EvalWindow w;
    w.clip = refs[i].clip;
    w.start = refs[i].start;
    w.source = clips[w.clip].ref.path;
    w.clean_motion = clips[w.clip].motion.slice(w.start, w.start + spec.length);
    w.clean = body_pose(w.clean_motion, joints);
    w.noisy = w.clean;
    std::mt19937_64 rng(spec.seed * 1000003ull + 17ull + i);
    add_noise(w.noisy, set.fps, spec.noise, rng);
    w.clean_positions_mm = positions_mm(w.clean_motion, joints, w.clean);
    if (i == 0) set.feet = find_foot_rig(w.clean_motion.skeleton());
    if (!set.feet.empty()) {
      w.clean_feet_mm = foot_point_positions_mm(w.clean_motion, set.feet);
      w.clean_contacts = detect_contacts(w.clean_feet_mm, set.fps, find_up_axis(w.clean_motion, set.feet));
      set.clean_feet.add(measure_feet(w.clean_feet_mm, w.clean_contacts, w.clean_feet_mm, set.fps));
      if (spec.noisy_contacts) {
        Motion noisy = w.clean_motion;
        set_body_pose(noisy, joints, w.noisy);
        w.noisy_contacts = detect_contacts(noisy, set.feet);
        set.noisy_vs_clean_contacts.add(compare_contacts(w.noisy_contacts, w.clean_contacts));
      }
    }
    set.windows.push_back(std::move(w));
  }
  return set;
}

namespace {

// Leg joints whose positions the contact-edge accel reads: knee, ankle and toe of each leg.
std::vector<int> leg_joints(const FootRig& rig) {
  std::vector<int> j;
  for (const Leg& l : rig.legs)
    for (int x : {l.knee, l.ankle, l.toe})
      if (x >= 0) j.push_back(x);
  return j;
}

// Adds the accel error of `joints` at each interior frame to near/away by whether the frame lies
// within kEdgeRadius frames of a contact edge of `c` inside the window.
void add_edge_accel(const Eigen::MatrixX3d& pe, const Eigen::MatrixX3d& pc, int J, const std::vector<int>& joints, const FootContacts& c,
                    double* near, long* n_near, double* away, long* n_away) {
  const int T = c.frames;
  std::vector<bool> is_near(T, false);
  for (int k = 0; k < c.points(); ++k)
    for (const auto& [a, b] : contact_runs(c, k))
      for (int edge : {a, b}) {
        if (edge <= 0 || edge >= T) continue;
        for (int f = std::max(0, edge - kEdgeRadius); f < std::min(T, edge + kEdgeRadius); ++f) is_near[f] = true;
      }
  const std::vector<double> e = accel_error_per_frame(pe, pc, T, J, joints);
  for (int f = 1; f + 1 < T; ++f) {
    if (is_near[f]) *near += e[f], ++*n_near;
    else *away += e[f], ++*n_away;
  }
}

}  // namespace

namespace {

// One row's sums over the windows, then its means.
struct RowSums {
  MethodRow row;
  double edge_near = 0, edge_away = 0, seconds = 0;
  long n_near = 0, n_away = 0;
  std::vector<double> frames;

  void add(const WindowSet& set, const EvalWindow& w, int index, const PoseMatrix& est, const std::vector<int>& legs) {
    Eigen::MatrixX3d est_positions;
    const WindowMetrics m =
        measure_window(w.clean_motion, set.joints, w.clean, est, &w.clean_positions_mm, set.spec.noise.space == NoiseSpace::Rotation, &est_positions);
    if (!set.feet.empty()) {
      Motion shown = w.clean_motion;
      set_body_pose(shown, set.joints, est);
      row.feet.add(measure_feet(w.clean_feet_mm, w.clean_contacts, foot_point_positions_mm(shown, set.feet), set.fps));
      if (!legs.empty())
        add_edge_accel(est_positions, w.clean_positions_mm, w.clean_motion.num_joints(), legs, w.noisy_contacts, &edge_near, &n_near, &edge_away, &n_away);
    }
    if (m.mpjpe_mm > row.worst_window_mpjpe || row.worst_window < 0) {
      row.worst_window_mpjpe = m.mpjpe_mm;
      row.worst_window = index;
      row.worst_window_clip = w.source;
      row.worst_window_start = w.start;
    }
    row.mse += m.mse;
    row.grad += m.grad;
    row.lap += m.lap;
    row.mpjpe_mm += m.mpjpe_mm;
    row.accel += m.accel;
    frames.insert(frames.end(), m.per_frame_mpjpe.begin(), m.per_frame_mpjpe.end());
  }

  MethodRow finish(size_t windows) {
    const double n = static_cast<double>(windows);
    row.mse /= n;
    row.grad /= n;
    row.lap /= n;
    row.mpjpe_mm /= n;
    row.accel /= n;
    row.ms_per_clip = 1000.0 * seconds / n;
    row.accel_contact_edges = n_near ? edge_near / n_near : 0;
    row.accel_away_from_edges = n_away ? edge_away / n_away : 0;
    std::sort(frames.begin(), frames.end());
    if (!frames.empty()) {
      row.mpjpe_max = frames.back();
      row.mpjpe_p95 = frames[std::min(frames.size() - 1, static_cast<size_t>(0.95 * (frames.size() - 1) + 0.5))];
    }
    return row;
  }
};

}  // namespace

std::vector<MethodRow> evaluate_method_rows(const Method& method, const WindowSet& set, const MethodRunOptions& options) {
  if (options.streaming && !method.requirements().streams())
    throw InputError("--streaming", method.name() + " does not stream: it needs the whole window at once");
  const bool pins = options.keep_contacts && !set.feet.empty();
  RowSums plain, pinned;
  plain.row.method = method.name();
  pinned.row.method = method.name() + kPinnedRowSuffix;
  const std::vector<int> legs = leg_joints(set.feet);
  TrackInfo info;
  info.kind = TrackKind::BodyPose;
  info.fps = set.fps;
  info.joints = set.joints;
  info.name = "evaluation window";
  for (size_t i = 0; i < set.windows.size(); ++i) {
    const EvalWindow& w = set.windows[i];
    info.skeleton = w.clean_motion.shared_skeleton();
    const auto t0 = std::chrono::steady_clock::now();
    const PoseMatrix est = options.streaming ? run_as_stream(method, view_of(w.noisy), info) : method.denoise(w.noisy, info);
    const auto t1 = std::chrono::steady_clock::now();
    plain.seconds += std::chrono::duration<double>(t1 - t0).count();
    if (options.keep_contacts) {
      PoseMatrix held = est;
      if (pins) {
        Motion m = w.clean_motion;
        set_body_pose(m, set.joints, est);
        if (options.streaming) {
          Motion noisy = w.clean_motion;
          set_body_pose(noisy, set.joints, w.noisy);
          FootContacts decided;
          const int lookahead = method.requirements().lookahead;
          held = body_pose(keep_contacts_streaming(m, noisy, set.feet, lookahead, &decided), set.joints);
          pinned.row.stream_contacts.add(compare_contacts(decided, w.clean_contacts));
          pinned.row.stream_lookahead = lookahead;
        } else {
          held = body_pose(keep_contacts(m, set.feet, w.noisy_contacts), set.joints);
        }
      }
      pinned.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      pinned.add(set, w, static_cast<int>(i), held, legs);
    }
    plain.add(set, w, static_cast<int>(i), est, legs);
  }
  std::vector<MethodRow> rows{plain.finish(set.windows.size())};
  if (options.keep_contacts) rows.push_back(pinned.finish(set.windows.size()));
  return rows;
}

MethodRow evaluate_method(const Method& method, const WindowSet& set, const MethodRunOptions& options) {
  return evaluate_method_rows(method, set, options).back();
}

}  // namespace mdn
