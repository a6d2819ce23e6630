// The report of viz/report.hpp for keypoint tracks: one self-contained HTML page plus report.md,
// metrics.json and the images beside them.
//
// Contract. The clean, noisy and denoised tracks have one layout, dimension and frame count. The
// page shows the metric table (eval/keypoint_metrics.hpp, and the foot skate of eval/keypoint_feet.hpp
// on 3D tracks of a layout with legs: the numbers `mdn eval --clean` prints for the same files), per-point MPJPE bars, the coordinates over time of the three points the
// noise moves most, the feet over time (viz/foot_plot.hpp, on 3D tracks of a layout with legs), a
// filmstrip and the render GIF (clean | noisy | denoised...).
#pragma once

#include <string>
#include <vector>

#include "mdn/core/keypoints.hpp"

namespace mdn {

struct KeypointReportInput {
  Keypoints clean, noisy;
  std::vector<Keypoints> denoised;
  std::vector<std::string> labels;  // one per denoised track
  std::string title = "mdn keypoint denoising report";
  int gif_frames = 150;
};

/// Returns the HTML page's path.
std::string write_keypoint_report(const KeypointReportInput& in, const std::string& folder);

}  // namespace mdn
