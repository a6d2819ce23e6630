// Training the learned foot-contact detector (feet/contact_net.hpp): `mdn train-contacts`.
//
// Contract. Each folder of `data` holds clips of one skeleton with legs (feet/foot_rig.hpp) and is
// split as `mdn eval` splits it (eval/evaluation.hpp: PROTOCOL.md for the shared data, a
// validation fraction by file for a user's own). Each epoch draws, per folder and per noise level
// of `sigmas`, `windows` windows of 60 frames from the training clips with the protocol's noise
// (eval/protocol.hpp, seeds from `seed` and the epoch), and per level of `correlated_sigmas` as
// many with the protocol's correlated noise (a drift), and trains on the features of the noisy
// windows and of the clean ones against the contacts the thresholds detect on the clean windows
// (feet/contacts.hpp), binary cross-entropy, Adam, a cosine schedule from `lr`, in batches of
// `batch` foot points. Validation: `validation_windows` windows of each folder's validation
// clips at `validation_sigma` (fixed seed); the objective is the mean over folders of the share
// of point-frames where the detector, its decisions cleaned as detect_contacts cleans them, and
// the clean detection disagree, at the decision threshold (-1 to 1 by 1/8) that makes it least,
// written into the file. Correlated-noise validation windows at `validation_sigma` are reported
// beside it when `correlated_sigmas` is not empty. With `keypoint_scales`,
// each epoch also draws, per folder and scale, `windows` windows of the training clips as h36m-17
// keypoint tracks (eval/keypoints_from_motion.hpp) with the estimator noise at that scale
// (noise/keypoint_noise.hpp; missing points filled as detect_contacts fills them), labelled by the
// thresholds on the clean track, and the objective's mean also takes each folder's validation
// keypoint windows at scale 1. The best epoch's network
// is written to `out` (JSON, atomically); checkpoints go to `checkpoints` (default: out with
// .ckpt), `resume` continues from the newest good one (train/checkpoint.hpp).
//
// `ensemble_contact_detectors` joins trained detector files into one whose logit is the mean of
// theirs (`mdn train-contacts --ensemble`) and chooses its threshold as training does, on the
// validation windows that training with the same options draws (those of `data`, `seed`,
// `validation_*`, keypoint windows where `keypoint_scales` is not empty); the other options are
// not read. InputError on fewer than two members, a member that cannot be read or is an
// ensemble itself, or members of different frame rates.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mdn {

struct ContactTrainOptions {
  std::vector<std::string> data;
  std::string out;
  std::string checkpoints;
  int epochs = 12, hidden = 48, windows = 2000, batch = 256;
  std::vector<double> sigmas = {0.03, 0.06, 0.1, 0.15, 0.2};
  std::vector<double> correlated_sigmas = {0.05, 0.1};  // correlated noise (the protocol's, 0.1 s) also trained on
  std::vector<double> keypoint_scales;  // estimator keypoint noise levels also trained on (none by default)
  double lr = 3e-3;
  int validation_windows = 500;
  double validation_sigma = 0.1;
  unsigned long long seed = 0;
  int threads = 1, patience = 0, stop_after = 0;
  bool resume = false, quiet = false;
  std::string command_line;
};

struct ContactTrainResult {
  int epochs_run = 0, best_epoch = 0;
  double best_agreement = 0, seconds = 0;
  nlohmann::json history;
};

ContactTrainResult train_contact_detector(const ContactTrainOptions& options);

struct ContactEnsembleResult {
  double agreement = 0, seconds = 0;  // the objective's mean agreement at `threshold`
  float threshold = 0;
  std::string line;  // each validation set's agreement, as training prints it
};

ContactEnsembleResult ensemble_contact_detectors(const ContactTrainOptions& options, const std::vector<std::string>& members);

}  // namespace mdn
