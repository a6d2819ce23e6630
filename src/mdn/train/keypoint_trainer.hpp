// Training the skeleton-agnostic network (nn/agnostic_net.hpp) as a keypoint denoiser on keypoint
// tracks made from mocap: `mdn train-denoiser --arch graph --keypoints LAYOUT --data A --data B`.
//
// Contract. Each folder is split as its tables split it (eval/evaluation.hpp's load_split_clips:
// PROTOCOL.md's rule, or the stated one for other folders) and its training clips become 3D
// tracks of `layout` in mm (eval/keypoints_from_motion.hpp). Every step draws one folder (in
// proportion to the square root of its training frames) and `batch` windows of `window` frames
// from it (clip in proportion to its length), with `augment` played at a random speed (0.5x to 2x,
// linear interpolation: the frame rates estimators run at) and reversed; a `two_d_share` of the
// steps see their windows through the evaluation's camera (eval/camera_projection.hpp) from a
// random azimuth, in pixels. With `augment`, a `layout_share` of the steps (default half) draw their windows from the
// skeleton's own joints (every joint not at its parent's place) instead, through a random layout
// of them (each point kept with one probability in [0.4, 1], at least 8, each bone from the
// nearest kept ancestor): the network must learn no one layout's tree (a model trained on
// h36m-17 alone moved COCO-17 and BODY_25B points towards where h36m-17's would be). Each window gets the estimator noise (noise/keypoint_noise.hpp) with
// its jitter and drift scaled by a log-uniform factor in [0.25, 2.5] and its outlier, swap and
// missing rates by a uniform one in [0, 2], or, one window in five, Gaussian jitter alone (sigma
// log-uniform in [2, 80] mm); missing points are filled as the clip driver fills them
// (core/missing_points.hpp). The loss, in each window's own frame (nn/keypoint_windows.hpp):
//   mean point distance + w_acc * mean squared error of the second differences.
// After each epoch every folder's fixed validation set (100 windows, 3D, the estimator noise at
// 1.5x: an input MPJPE near 60 mm) is measured; the objective is the mean MPJPE (mm) over the
// folders, and the best epoch is written to `out` with its sidecar ("domain": "keypoints").
// Checkpoints, --resume, --stop-after, patience and the progress line work as for the other
// denoisers. One process (no data parallelism); a stream model (--stream) is refused.
#pragma once

#include "mdn/train/denoiser_trainer.hpp"

namespace mdn {

DenoiserTrainResult train_keypoint_denoiser(const DenoiserTrainOptions& options);

}  // namespace mdn
