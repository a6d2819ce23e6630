// The evaluation protocols of PROTOCOL.md: a set of windows drawn from a split, a noise model,
// and the table of every method measured the same way.
//
// Contract. `build_window_set` draws `windows` windows of `length` frames uniformly (clip, then
// start) with `seed`, from clips prepared as the dataset prepares them (30 fps, T-pose dropped),
// and adds noise with seed `seed * 1000003 + 17 + i` to window i; root and non-body joints keep
// their clean values. `evaluate_method` runs a method on every window on the calling thread and
// averages the metrics; ms/clip is the mean wall time of one window's denoise call. Each window
// reaches the method as the body-pose track of its skeleton (denoise/method.hpp), noise and all.
// Foot metrics (feet/) use the contacts detected on each clean window; with `keep_contacts`
// the same run's output is also pinned on the contacts detected on the noisy window (the input
// alone, as a user's clip) and measured as a second row, whose name gets " +keep-contacts".
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mdn/data/dataset.hpp"
#include "mdn/denoise/method.hpp"
#include "mdn/eval/metrics.hpp"
#include "mdn/feet/foot_metrics.hpp"
#include "mdn/noise/noise_model.hpp"

namespace mdn {

/// The name of a row with its method's feet pinned (`--keep-contacts`) is the method's plus this.
inline constexpr const char* kPinnedRowSuffix = " +keep-contacts";
inline bool is_pinned_row(const std::string& method) {
  const std::string suffix = kPinnedRowSuffix;
  return method.size() >= suffix.size() && method.compare(method.size() - suffix.size(), suffix.size(), suffix) == 0;
}

struct WindowSetSpec {
  int windows = 100;
  int length = 60;
  NoiseSpec noise;
  unsigned long long seed = 0;
  bool noisy_contacts = true;  // false: no detection on the noisy windows (their contacts stay empty)
};

struct EvalWindow {
  Motion clean_motion;
  PoseMatrix clean, noisy;
  Eigen::MatrixX3d clean_positions_mm;
  Eigen::MatrixXd clean_feet_mm;  // foot points (feet/foot_rig.hpp), frames x 3P
  FootContacts clean_contacts;
  FootContacts noisy_contacts;    // detected on the noisy window: what --keep-contacts pins
  int clip = 0, start = 0;
  std::string source;  // the clip's file
};

struct WindowSet {
  WindowSetSpec spec;
  std::vector<int> joints;
  std::vector<EvalWindow> windows;
  double fps = 30;
  FootRig feet;             // of the first window's skeleton (empty: no foot metrics)
  FootMetrics clean_feet;   // the clean windows' own foot metrics (real mocap skates a little)
  ContactAgreement noisy_vs_clean_contacts;  // detection on the noisy windows against the clean ones
};

WindowSet build_window_set(const std::vector<DatasetClip>& clips, const std::vector<int>& joints, const WindowSetSpec& spec);

struct MethodRow {
  std::string method;
  std::string chosen_on_validation;  // parameters picked on validation ("" when given or none)
  std::vector<std::pair<std::string, double>> validation_scores;  // each grid candidate and its validation score
  double mse = 0, grad = 0, lap = 0, mpjpe_mm = 0, accel = 0, ms_per_clip = 0;
  double mpjpe_p95 = 0, mpjpe_max = 0;  // over frames
  double worst_window_mpjpe = 0;          // the largest window MPJPE (do-no-harm: compare with noisy's)
  int worst_window = -1;                  // its index in the window set
  std::string worst_window_clip;          // its clip's file
  int worst_window_start = -1;            // and first frame (30 fps)
  FootMetrics feet;                       // feet/foot_metrics.hpp
  /// Accel error (mm/frame^2) of the legs' knee, ankle and toe joints on frames within
  /// `kEdgeRadius` frames of a contact's start or end (the contacts detected on the noisy window,
  /// edges inside the window), and on the other interior frames.
  double accel_contact_edges = 0, accel_away_from_edges = 0;
  /// Streaming with keep_contacts: the contacts the stream decided as frames arrived
  /// (feet/foot_pin_stream.hpp) against the clean window's, and the lookahead they had.
  ContactAgreement stream_contacts;
  int stream_lookahead = -1;
};

inline constexpr int kEdgeRadius = 5;

struct MethodRunOptions {
  bool keep_contacts = false;  // pin the feet (feet/keep_contacts.hpp) on the contacts detected on the noisy window
  bool streaming = false;      // each window fed one frame at a time (denoise/stream_run.hpp); with keep_contacts,
                               // the feet pinned as a stream pins them (feet/foot_pin_stream.hpp)
};

/// The method's row and, with `keep_contacts`, its " +keep-contacts" row after it, both from one
/// run of the method per window (the pinned row's ms/clip counts the method and the pins).
std::vector<MethodRow> evaluate_method_rows(const Method& method, const WindowSet& set, const MethodRunOptions& options = {});
/// The last of those rows: the pinned one with `keep_contacts`.
MethodRow evaluate_method(const Method& method, const WindowSet& set, const MethodRunOptions& options = {});

}  // namespace mdn
