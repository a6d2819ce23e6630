// A report comparing denoised clips with their clean and noisy versions: one self-contained HTML
// page (images embedded) plus report.md, metrics.json and the images beside them.
//
// Contract. The page shows the metric table (eval/clip_comparison.hpp: the same numbers
// `mdn eval --clean --noisy --denoised` prints), the rotation curves of the three joints the
// noise affects most, per-joint MPJPE bars, the speed and acceleration magnitude over time, a
// filmstrip and the render GIF (clean | noisy | denoised...), and where the skeleton has legs the
// foot metrics and the feet plot (viz/foot_plot.hpp). `notes` lines are shown at the top. The
// table marks each column's best method and the page recommends one (viz/metric_table.hpp: the
// lowest MPJPE, then accel); the 3D viewer (viz/viewer_page.hpp) shows the clips of the GIF with
// each frame's MPJPE and accel error, or, where its script was not built, a line saying so (and
// in `warnings`).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/eval/clip_comparison.hpp"

namespace mdn {

struct ReportInput {
  Motion clean, noisy;
  std::vector<Motion> denoised;
  std::vector<std::string> labels;       // one per denoised clip
  std::vector<double> ms_per_clip;       // optional, one per denoised clip
  std::vector<int> joints;               // body joints compared
  std::vector<std::string> notes;
  std::string title = "mdn denoising report";
  int gif_frames = 150;
};

struct ReportOutput {
  std::vector<ClipComparison> rows;  // noisy first, then each denoised clip
  std::string html_path;
  std::string recommended;            // the label of the method the page recommends
  std::vector<std::string> warnings;  // what the page left out, and why
};

ReportOutput write_report(const ReportInput& in, const std::string& folder);
std::string base64(const std::string& bytes);
/// The text with <, > and & escaped for HTML.
std::string html_escape(const std::string& s);
/// FOLDER/report.html, written atomically: the reports' page (style, the escaped title as a
/// heading), `body_html` as given, then each (heading, file in `folder`) image embedded. Returns
/// its path.
std::string write_html_page(const std::string& folder, const std::string& title, const std::string& body_html,
                            const std::vector<std::pair<std::string, std::string>>& images);

}  // namespace mdn
