#include "mdn/viz/foot_plot.hpp"

#include <algorithm>

#include "mdn/io/input_error.hpp"

namespace mdn {

namespace {

// The panels from each clip's foot points (mm, frames x 3 per point) and the first clip's contacts.
Figure foot_panels(const std::vector<Eigen::MatrixXd>& pos, const std::vector<double>& fps, const std::vector<std::string>& labels, const FootRig& rig,
                   const FootContacts& contacts) {
  Figure fig;
  fig.columns = 2;
  const UpAxis up = contacts.up;
  for (size_t k = 0; k < rig.points.size(); ++k) {
    Panel height, speed;
    height.title = rig.points[k].name + " height";
    height.ylabel = "mm above the ground";
    speed.title = rig.points[k].name + " speed";
    speed.ylabel = "mm/s";
    for (Panel* p : {&height, &speed}) {
      p->xlabel = "time (s)";
      for (const auto& [a, b] : contact_runs(contacts, static_cast<int>(k))) p->shaded.emplace_back(a / fps[0], b / fps[0]);
    }
    for (size_t c = 0; c < pos.size(); ++c) {
      Series h, v;
      h.label = v.label = labels[c];
      const Eigen::Index T = pos[c].rows();
      for (Eigen::Index f = 0; f < T; ++f) {
        h.x.push_back(f / fps[c]);
        h.y.push_back(up.sign * pos[c](f, 3 * static_cast<Eigen::Index>(k) + up.axis) - contacts.ground_mm);
        const Eigen::Index a = std::max<Eigen::Index>(0, f - 1), b = std::min<Eigen::Index>(T - 1, f + 1);
        v.x.push_back(f / fps[c]);
        v.y.push_back(b > a ? (pos[c].block<1, 3>(b, 3 * k) - pos[c].block<1, 3>(a, 3 * k)).norm() * fps[c] / static_cast<double>(b - a) : 0.0);
      }
      height.series.push_back(h);
      speed.series.push_back(v);
    }
    fig.panels.push_back(height);
    fig.panels.push_back(speed);
  }
  return fig;
}

}  // namespace

Figure foot_figure(const std::vector<Motion>& clips, const std::vector<std::string>& labels, const FootRig& rig) {
  if (clips.empty() || rig.empty()) return foot_panels({}, {}, labels, rig, FootContacts());
  std::vector<Eigen::MatrixXd> pos;
  std::vector<double> fps;
  for (size_t c = 0; c < clips.size(); ++c) {
    const std::string diff = clips[0].skeleton().topology_difference(clips[c].skeleton());
    if (!diff.empty()) throw InputError(labels[c], "not the skeleton of " + labels[0] + ": " + diff);
    pos.push_back(foot_point_positions_mm(clips[c], rig));
    fps.push_back(clips[c].fps());
  }
  return foot_panels(pos, fps, labels, rig, detect_contacts(clips[0], rig));
}

Figure foot_figure(const std::vector<Keypoints>& clips, const std::vector<std::string>& labels, const FootRig& rig) {
  if (clips.empty() || rig.empty()) return foot_panels({}, {}, labels, rig, FootContacts());
  const double unit = keypoint_unit_mm(clips[0], rig);
  std::vector<Eigen::MatrixXd> pos;
  std::vector<double> fps;
  for (size_t c = 0; c < clips.size(); ++c) {
    if (clips[c].layout().name() != clips[0].layout().name() || clips[c].dims() != clips[0].dims())
      throw InputError(labels[c], "not the layout of " + labels[0] + " (" + clips[0].layout().name() + ", " + std::to_string(clips[0].dims()) + "D)");
    pos.push_back(foot_point_positions(clips[c], rig) * unit);
    fps.push_back(clips[c].fps());
  }
  return foot_panels(pos, fps, labels, rig, detect_contacts(clips[0], rig, unit));
}

}  // namespace mdn
