#include "mdn/train/prior_data.hpp"

#include "mdn/io/input_error.hpp"
#include "mdn/util/progress.hpp"

namespace mdn {

namespace {

PriorData load_impl(const std::string& folder, const DatasetOptions& options, const std::vector<std::string>* names, bool quiet) {
  auto refs = scan_clips(folder, options.split ? &*options.split : nullptr);
  Progress bar("loading clips", static_cast<long>(refs.size()), quiet);
  auto clips = load_clips(refs, options, [&](int done, int) { bar.update(done); });
  bar.finish();
  PriorData d;
  d.fps = options.fps;
  const Skeleton& sk = clips.front().motion.skeleton();
  for (const auto& c : clips) {
    const std::string diff = sk.topology_difference(c.motion.skeleton());
    if (!diff.empty()) throw InputError(c.ref.path, "skeleton differs from the folder's first clip (" + clips.front().ref.path + "): " + diff);
  }
  d.skeleton = sk;
  std::vector<DatasetClip> train;
  for (const auto& c : clips)
    if (c.ref.split == Split::Train) train.push_back(c);
  if (train.empty()) throw InputError(folder, "no clip falls in the training split");
  if (names) {
    d.body_joints = joints_by_name(sk, *names, folder);
  } else {
    d.body_joints = select_moving_joints(train);
    if (d.body_joints.empty()) throw InputError(folder, "no joint moves in the training split");
  }
  d.fixed_rotations.assign(train.front().motion.rotations_of(0), train.front().motion.rotations_of(0) + sk.num_joints());
  for (const auto& c : clips) {
    PoseMatrix p = body_pose(c.motion, d.body_joints);
    switch (c.ref.split) {
      case Split::Train: d.train.push_back(std::move(p)); d.train_clips.push_back(c.ref.path); break;
      case Split::Validation: d.validation.push_back(std::move(p)); d.validation_clips.push_back(c.ref.path); break;
      case Split::Test: d.test.push_back(std::move(p)); d.test_clips.push_back(c.ref.path); break;
    }
  }
  return d;
}

}  // namespace

PriorData PriorData::load(const std::string& folder, const DatasetOptions& options, bool quiet) {
  return load_impl(folder, options, nullptr, quiet);
}

PriorData PriorData::load_with_joints(const std::string& folder, const DatasetOptions& options, const std::vector<std::string>& names,
                                      bool quiet) {
  return load_impl(folder, options, &names, quiet);
}

PoseMatrix stack_rows(const std::vector<PoseMatrix>& clips) {
  Eigen::Index rows = 0, cols = clips.empty() ? 0 : clips[0].cols();
  for (const auto& c : clips) rows += c.rows();
  PoseMatrix out(rows, cols);
  Eigen::Index r = 0;
  for (const auto& c : clips) {
    out.middleRows(r, c.rows()) = c;
    r += c.rows();
  }
  return out;
}

}  // namespace mdn
