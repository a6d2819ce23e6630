// The interactive 3D viewer of report and view pages: clips as skeletons (three.js, the script
// viewer/src/viewer.js bundled by the build), side by side or overlaid, play / step / a frame
// slider / speed, an orbit camera over a ground grid, each frame's metrics beside the figure and
// the foot contacts as discs on the ground.
//
// Contract. `viewer_html` returns an HTML fragment: a <div id="mdn-viewer">, the scene as JSON in
// <script type="application/json" id="mdn-viewer-data">, and the bundled script inline, so a page
// holding it opens from disk with no server and no network. One fragment per page. The scene:
// every clip's points per frame (Motion: joints then End Sites by forward kinematics; Keypoints:
// the points, 2D ones in the plane z = 0), expressed with the clip's up axis as +Y
// (viz/figure_geometry.hpp's view axes), in mm where the unit is known (keypoint tracks by
// eval/keypoint_metrics.hpp's keypoint_unit; 2D in pixels), centred on the first clip's mean
// position with the lowest point of the first clip (its 1st percentile per frame) as the ground,
// y = 0. Positions are quantised to int16 at the larger of (largest |coordinate|) / 32000 and
// 1/2000 of the first clip's tallest pose (0.85 mm on a 1.7 m figure), stored per point and
// coordinate as the first value then wrapping differences, all low bytes then all high bytes,
// deflated (zlib) and base64'd; missing
// points as [point, begin, end) runs. Each clip carries its own names, bones, sides, frame rate,
// series colour (viz/plot.hpp) and `metrics` (name -> one value per frame, shown beside the
// figure). With `reference` >= 0, joints of the clips with as many points are coloured by their
// distance to that clip's (0 green, 25 yellow, 50+ red, in the scene's unit). Motions whose
// skeleton has legs, and 3D keypoints of a layout with legs (feet/foot_rig.hpp), carry their foot
// contacts (feet/contacts.hpp, detected on that clip) as [begin, end) runs per foot point. A scene whose JSON would pass `max_bytes` keeps
// every k-th frame (the smallest k that fits; `frame_step` says which, `fps` is the kept rate),
// so that a long clip at a high rate still makes a page that loads.
//
// The bundled script is read at run time from $MDN_VIEWER_JS, else from the installation's
// share/mdn/viewer/viewer.js (util/install_paths.hpp), else from the path the build wrote it to. `viewer_script_path` says where it looked; `viewer_available` whether it is there.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mdn/core/clip.hpp"

namespace mdn {

struct ViewerClip {
  std::string label;
  Clip clip;
  std::map<std::string, std::vector<double>> metrics;  // per frame of this clip
};

struct ViewerScene {
  std::vector<ViewerClip> clips;
  int reference = -1;  // index of the clip the joint colours measure against, -1 for none
  size_t max_bytes = 6'000'000;  // the scene's JSON: past it, every k-th frame is kept
};

std::string viewer_script_path();
bool viewer_available();
/// std::runtime_error saying where the script was looked for and how to get it, unless available.
void require_viewer();

/// The scene's JSON (the data part of the fragment).
std::string viewer_scene_json(const ViewerScene& scene);
/// The fragment; std::runtime_error naming the script's path when it was not built.
std::string viewer_html(const ViewerScene& scene);

/// The reports' viewer part: a heading, how to drive it and `intro`, then the fragment; where the
/// script was not built, a line saying so instead, also added to `warnings` when given.
std::string viewer_section_html(const ViewerScene& scene, const std::string& intro, std::vector<std::string>* warnings = nullptr);

/// A page holding only the viewer (and the clips' one-line descriptions), written atomically.
void write_viewer_page(const std::string& path, const std::string& title, const ViewerScene& scene);

}  // namespace mdn
