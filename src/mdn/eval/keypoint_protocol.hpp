// `mdn eval --keypoints LAYOUT`: the protocol on keypoint tracks made from the shared mocap.
//
// Contract. The clips of a data folder are split and prepared as for the rotation tables
// (PROTOCOL.md; eval/evaluation.hpp's load_split_clips), turned into 3D tracks of `layout` in mm
// (eval/keypoints_from_motion.hpp), and windows of `length` frames drawn with `seed` as
// build_window_set draws them; window i gets the keypoint noise `noise` with seed
// seed * 1000003 + 17 + i (noise/keypoint_noise.hpp). Each method given without parameters is
// tuned on the validation windows by the lowest MPJPE; every method is then measured on the test
// windows (metrics of eval/keypoint_metrics.hpp, averaged over windows), and on the point-frames
// the noise swapped or missed alone ("affected MPJPE"). With `split` "validation" the rows are
// measured on the validation windows instead (the tuned filters on their tuning windows).
// On 3D tracks of a layout with legs (feet/foot_rig.hpp), each row also has the foot metrics of
// docs/feet.md on the layout's ankles and toes, against the contacts detected on the clean window,
// and the table the agreement of the contacts detected on the noisy windows with them. With
// `keep_contacts`, each method has a second row, its estimate's feet pinned (feet/keep_contacts.hpp)
// on the contacts detected on the noisy window.
// With `lookahead` 0 or more, the streaming evaluation: every method must stream, one with a
// lookahead parameter runs at this one (eval/streaming_methods.hpp), and the +keep-contacts rows
// pin the feet as a stream does (feet/foot_pin_stream.hpp), frame t on contacts decided on the
// noisy frames up to t + the method's lookahead; the table also says how those contacts agree
// with the clean ones.
// With `dims` 2, each window's 3D track is first seen by `camera` (eval/camera_projection.hpp)
// from an azimuth drawn for that window (uniform, seed seed * 1000003 + 29 + i), and the noise,
// still given in mm at the subject, is imaged at the camera's scale (pixels_per_mm): the tables
// are in pixels.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mdn/denoise/registry.hpp"
#include "mdn/eval/camera_projection.hpp"
#include "mdn/eval/keypoint_metrics.hpp"
#include "mdn/feet/contacts.hpp"
#include "mdn/feet/foot_metrics.hpp"
#include "mdn/noise/keypoint_noise.hpp"

namespace mdn {

struct KeypointEvalOptions {
  std::string data, layout = "h36m-17";
  std::vector<std::string> methods;
  KeypointNoiseSpec noise;
  std::string noise_name = "estimator";
  int dims = 3;
  PinholeCamera camera;
  unsigned long long seed = 0;
  int windows = 100, length = 60;
  std::string split = "test";  // "validation": measured on the tuning windows (to choose among models without test)
  const MethodRegistry* registry = nullptr;
  MethodContext context;
  bool quiet = false;
  bool keep_contacts = false;  // each method also with its output's feet pinned (row METHOD +keep-contacts; 3D, a layout with legs)
  int lookahead = -1;          // >= 0: the streaming evaluation at this lookahead
};

struct KeypointRow {
  std::string method, chosen;
  KeypointMetrics metrics;
  FootMetrics feet;  // 3D tracks of a layout with legs
  double affected_mpjpe = 0;
  long affected = 0;
};

struct KeypointTable {
  std::string title;
  std::string unit = "mm";  // "px" for 2D
  std::vector<KeypointRow> rows;
  bool has_feet = false;           // 3D, a layout with legs (feet/foot_rig.hpp): the rows' foot metrics
  FootMetrics clean_feet;          // the clean test windows' own
  ContactAgreement contacts;       // contacts detected on the noisy windows against the clean ones
  /// Streaming +keep-contacts rows, by the method's lookahead: the contacts its streams decided
  /// against the clean ones (the same for every method of that lookahead).
  std::map<int, ContactAgreement> stream_contacts;
};

KeypointTable run_keypoint_evaluation(const KeypointEvalOptions& options);
std::string keypoint_markdown(const KeypointTable& table);

}  // namespace mdn
