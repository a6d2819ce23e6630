#include "mdn/io/amass.hpp"

#include <cmath>

#include "mdn/io/input_error.hpp"
#include "mdn/io/npy.hpp"

namespace mdn {

const std::vector<std::string>& smpl_joint_names() {
  static const std::vector<std::string> names = {
      "pelvis",     "left_hip",       "right_hip",      "spine1",      "left_knee",   "right_knee",
      "spine2",     "left_ankle",     "right_ankle",    "spine3",      "left_foot",   "right_foot",
      "neck",       "left_collar",    "right_collar",   "head",        "left_shoulder", "right_shoulder",
      "left_elbow", "right_elbow",    "left_wrist",     "right_wrist", "left_hand",   "right_hand"};
  return names;
}

const std::vector<int>& smpl_parents() {
  static const std::vector<int> p = {-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21};
  return p;
}

namespace {

constexpr int kJoints = 24;

Skeleton smpl_skeleton_with_offsets(const std::vector<Vec3>& offsets) {
  std::vector<Joint> joints(kJoints);
  std::vector<EndSite> ends;
  for (int j = 0; j < kJoints; ++j) {
    joints[j].name = smpl_joint_names()[j];
    joints[j].parent = smpl_parents()[j];
    joints[j].offset = offsets[j];
    if (j == 0) joints[j].channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    joints[j].channels.insert(joints[j].channels.end(), {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation});
  }
  return Skeleton(std::move(joints), std::move(ends), 1000.0);
}

const NpyArray& need(const Npz& z, const std::string& key, const std::string& path) {
  auto it = z.find(key);
  if (it == z.end()) throw InputError(path, "missing key '" + key + "'");
  if (it->second.is_string()) throw InputError(path + ":" + key, "expected numbers, found strings");
  return it->second;
}

std::string shape_text(const NpyArray& a) {
  std::string s = "(";
  for (size_t i = 0; i < a.shape.size(); ++i) s += (i ? ", " : "") + std::to_string(a.shape[i]);
  return s + ")";
}

}  // namespace

Skeleton default_smpl_skeleton() {
  // Fractions of body height H (Winter, Biomechanics and Motor Control of Human Movement, segment
  // lengths): hip joint 0.530 H, knee 0.285 H, ankle 0.039 H, shoulder 0.818 H at +-0.13 H, upper
  // arm 0.186 H, forearm 0.146 H, chin 0.870 H. +X is the figure's left, +Y up, +Z forward.
  const double H = 1.70;
  const double t[kJoints][3] = {
      {0, 0.560, 0},        {0.050, -0.030, 0},   {-0.050, -0.030, 0},  {0, 0.060, -0.005},
      {0.005, -0.245, 0.005}, {-0.005, -0.245, 0.005}, {0, 0.080, 0.010}, {0, -0.246, -0.020},
      {0, -0.246, -0.020},  {0, 0.035, 0.002},    {0.010, -0.030, 0.070}, {-0.010, -0.030, 0.070},
      {0, 0.135, -0.010},   {0.040, 0.080, -0.010}, {-0.040, 0.080, -0.010}, {0, 0.050, 0.030},
      {0.090, 0.005, -0.005}, {-0.090, 0.005, -0.005}, {0.186, 0, 0},     {-0.186, 0, 0},
      {0.146, 0, 0},        {-0.146, 0, 0},       {0.054, 0, 0},        {-0.054, 0, 0}};
  std::vector<Vec3> off(kJoints);
  for (int j = 0; j < kJoints; ++j) off[j] = Vec3(t[j][0], t[j][1], t[j][2]) * H;
  return smpl_skeleton_with_offsets(off);
}

Skeleton smpl_skeleton_from_model(const std::string& path, const std::vector<double>& betas, const ReadLimits& limits) {
  Npz z = read_npz(path, limits);
  const NpyArray& vt = need(z, "v_template", path);
  const NpyArray& jr = need(z, "J_regressor", path);
  const NpyArray& sd = need(z, "shapedirs", path);
  const NpyArray& kt = need(z, "kintree_table", path);
  if (vt.shape.size() != 2 || vt.shape[1] != 3) throw InputError(path + ":v_template", "expected shape (V, 3), found " + shape_text(vt));
  const int64_t V = vt.shape[0];
  if (jr.shape.size() != 2 || jr.shape[1] != V || jr.shape[0] < kJoints)
    throw InputError(path + ":J_regressor", "expected shape (24, " + std::to_string(V) + "), found " + shape_text(jr));
  if (sd.shape.size() != 3 || sd.shape[0] != V || sd.shape[1] != 3)
    throw InputError(path + ":shapedirs", "expected shape (" + std::to_string(V) + ", 3, B), found " + shape_text(sd));
  if (kt.shape.size() != 2 || kt.shape[0] != 2 || kt.shape[1] < kJoints)
    throw InputError(path + ":kintree_table", "expected shape (2, 24), found " + shape_text(kt));
  const int64_t KT = kt.shape[1];
  for (int j = 1; j < kJoints; ++j)
    if (static_cast<int>(kt.numbers[j]) != smpl_parents()[j])
      throw InputError(path + ":kintree_table", "joint " + std::to_string(j) + " has parent " +
                                                    std::to_string(static_cast<long>(kt.numbers[j])) + ", SMPL has " +
                                                    std::to_string(smpl_parents()[j]));
  (void)KT;
  const int64_t B = sd.shape[2];
  const int64_t nb = std::min<int64_t>(B, static_cast<int64_t>(betas.size()));
  std::vector<double> shaped(vt.numbers);
  for (int64_t v = 0; v < V; ++v)
    for (int c = 0; c < 3; ++c) {
      double s = 0;
      for (int64_t b = 0; b < nb; ++b) s += sd.numbers[(v * 3 + c) * B + b] * betas[b];
      shaped[v * 3 + c] += s;
    }
  std::vector<Vec3> J(kJoints, Vec3::Zero());
  for (int j = 0; j < kJoints; ++j)
    for (int64_t v = 0; v < V; ++v) {
      const double w = jr.numbers[j * V + v];
      if (w != 0) J[j] += w * Vec3(shaped[v * 3], shaped[v * 3 + 1], shaped[v * 3 + 2]);
    }
  std::vector<Vec3> off(kJoints);
  for (int j = 0; j < kJoints; ++j) off[j] = j == 0 ? J[0] : J[j] - J[smpl_parents()[j]];
  return smpl_skeleton_with_offsets(off);
}

namespace {
// Index in `s` of every SMPL joint (SMPL order), or empty when a joint or a parent link differs.
// A BVH written from an AMASS clip lists the joints depth-first, so the order may differ.
std::vector<int> smpl_joint_map(const Skeleton& s) {
  if (s.num_joints() != kJoints) return {};
  std::vector<int> map(kJoints);
  for (int j = 0; j < kJoints; ++j) {
    map[j] = s.find(smpl_joint_names()[j]);
    if (map[j] < 0) return {};
  }
  for (int j = 1; j < kJoints; ++j)
    if (s.parent(map[j]) != map[smpl_parents()[j]]) return {};
  return map;
}
}  // namespace

bool is_smpl_skeleton(const Skeleton& s) { return !smpl_joint_map(s).empty(); }

Motion read_amass(const std::string& path, const AmassReadOptions& options) {
  Npz z = read_npz(path, options.limits);
  const NpyArray& poses = need(z, "poses", path);
  if (poses.shape.size() != 2 || (poses.shape[1] != 72 && poses.shape[1] != 156))
    throw InputError(path + ":poses", "expected shape (N, 72) for SMPL or (N, 156) for SMPL-H, found " + shape_text(poses));
  const int64_t N = poses.shape[0];
  const int W = static_cast<int>(poses.shape[1]);
  const NpyArray& trans = need(z, "trans", path);
  if (trans.shape.size() != 2 || trans.shape[0] != N || trans.shape[1] != 3)
    throw InputError(path + ":trans", "expected shape (" + std::to_string(N) + ", 3), found " + shape_text(trans));
  const NpyArray* fr = nullptr;
  for (const char* k : {"mocap_framerate", "mocap_frame_rate"})
    if (z.count(k)) fr = &need(z, k, path);
  if (!fr) throw InputError(path, "missing key 'mocap_framerate'");
  if (fr->numbers.size() != 1 || !(fr->numbers[0] > 0) || !std::isfinite(fr->numbers[0]))
    throw InputError(path + ":mocap_framerate", "expected one positive number");
  auto src = std::make_shared<AmassSource>();
  src->format = "amass";
  src->pose_width = W;
  if (z.count("betas")) src->betas = need(z, "betas", path).numbers;
  if (z.count("gender")) {
    const NpyArray& g = z.at("gender");
    if (g.is_string() && !g.strings.empty()) src->gender = g.strings[0];
  }
  src->values.resize(N, W + 3);
  for (int64_t f = 0; f < N; ++f) {
    for (int c = 0; c < W; ++c) src->values(f, c) = poses.numbers[f * W + c];
    for (int c = 0; c < 3; ++c) src->values(f, W + c) = trans.numbers[f * 3 + c];
  }
  if (!options.allow_nonfinite)
    for (int64_t f = 0; f < N; ++f)
      for (int c = 0; c < W + 3; ++c)
        if (!std::isfinite(src->values(f, c)))
          throw InputError(path + ":" + (c < W ? "poses" : "trans"),
                           "non-finite value in frame " + std::to_string(f) + ", column " + std::to_string(c < W ? c : c - W) +
                               " (use --fill to treat it as missing)");
  Skeleton sk = options.smpl_model.empty() ? default_smpl_skeleton()
                                           : smpl_skeleton_from_model(options.smpl_model, src->betas, options.limits);
  Motion m(sk, fr->numbers[0], static_cast<int>(N));
  const Vec3 root_rest = sk.joint(0).offset;
  const int body_joints = W == 72 ? 24 : 22;
  std::vector<int> rows(N);
  for (int f = 0; f < N; ++f) {
    rows[f] = f;
    for (int j = 0; j < body_joints; ++j)
      m.rotation(f, j) = axis_angle_to_quat(Vec3(src->values(f, 3 * j), src->values(f, 3 * j + 1), src->values(f, 3 * j + 2)));
    m.translation(f, 0) = root_rest + Vec3(src->values(f, W), src->values(f, W + 1), src->values(f, W + 2));
  }
  m.set_source(std::move(src), std::move(rows));
  return m;
}

void write_amass(const Motion& m, const std::string& path) {
  const std::vector<int> map = smpl_joint_map(m.skeleton());
  if (map.empty())
    throw InputError(path, "this skeleton cannot be written as AMASS/SMPL npz (it needs the 24 SMPL joints; write .bvh instead)");
  const auto* src = dynamic_cast<const AmassSource*>(m.source().get());
  const int W = src ? src->pose_width : 72;
  const int N = m.num_frames();
  const int body_joints = W == 72 ? 24 : 22;
  std::vector<double> poses(static_cast<size_t>(N) * W, 0.0), trans(static_cast<size_t>(N) * 3);
  const Vec3 root_rest = m.skeleton().joint(map[0]).offset;
  std::vector<Vec3> prev(kJoints, Vec3::Zero());
  for (int f = 0; f < N; ++f) {
    const int r = src ? m.source_row(f) : -1;
    for (int j = 0; j < body_joints; ++j) {
      Vec3 v;
      if (r >= 0) {
        const Vec3 s(src->values(r, 3 * j), src->values(r, 3 * j + 1), src->values(r, 3 * j + 2));
        v = axis_angle_to_quat(s).coeffs() == m.rotation(f, map[j]).coeffs() ? s : axis_angle_near(m.rotation(f, map[j]), s);
      } else {
        v = axis_angle_near(m.rotation(f, map[j]), prev[j]);
      }
      prev[j] = v;
      for (int c = 0; c < 3; ++c) poses[static_cast<size_t>(f) * W + 3 * j + c] = v[c];
    }
    if (r >= 0)
      for (int c = 3 * body_joints; c < W; ++c) poses[static_cast<size_t>(f) * W + c] = src->values(r, c);
    Vec3 t = m.translation(f, map[0]) - root_rest;
    if (r >= 0) {
      const Vec3 st(src->values(r, W), src->values(r, W + 1), src->values(r, W + 2));
      if (root_rest + st == m.translation(f, map[0])) t = st;
    }
    for (int c = 0; c < 3; ++c) trans[static_cast<size_t>(f) * 3 + c] = t[c];
  }
  Npz z;
  z["poses"] = NpyArray::from_numbers({N, W}, std::move(poses));
  z["trans"] = NpyArray::from_numbers({N, 3}, std::move(trans));
  z["mocap_framerate"] = NpyArray::from_numbers({}, {m.fps()});
  std::vector<double> betas = src && !src->betas.empty() ? src->betas : std::vector<double>(10, 0.0);
  const int64_t nb = static_cast<int64_t>(betas.size());
  z["betas"] = NpyArray::from_numbers({nb}, std::move(betas));
  z["gender"] = NpyArray::from_string(src && !src->gender.empty() ? src->gender : "neutral");
  write_npz(path, z, true);
}

}  // namespace mdn
