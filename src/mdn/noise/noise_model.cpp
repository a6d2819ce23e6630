#include "mdn/noise/noise_model.hpp"

#include "mdn/core/motion_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace mdn {

NoiseKind parse_noise_kind(const std::string& n) {
  if (n == "gaussian" || n == "iid") return NoiseKind::Gaussian;
  if (n == "correlated" || n == "jitter") return NoiseKind::Correlated;
  if (n == "spikes" || n == "outliers") return NoiseKind::Spikes;
  if (n == "dropout" || n == "dropped") return NoiseKind::Dropout;
  throw std::invalid_argument("unknown noise model '" + n + "' (gaussian, correlated, spikes, dropout)");
}

std::string noise_kind_name(NoiseKind k) {
  switch (k) {
    case NoiseKind::Gaussian: return "gaussian";
    case NoiseKind::Correlated: return "correlated";
    case NoiseKind::Spikes: return "spikes";
    default: return "dropout";
  }
}

std::string describe(const NoiseSpec& s) {
  std::string d;
  switch (s.kind) {
    case NoiseKind::Gaussian: d = fmt::format("gaussian sigma={:g}", s.sigma); break;
    case NoiseKind::Correlated: d = fmt::format("correlated sigma={:g} correlation_time={:g}s", s.sigma, s.correlation_time); break;
    case NoiseKind::Spikes: d = fmt::format("spikes probability={:g} magnitude={:g}rad", s.spike_probability, s.spike_magnitude); break;
    case NoiseKind::Dropout: d = fmt::format("dropout probability={:g} max_frames={}", s.dropout_probability, s.dropout_max_frames); break;
  }
  if (s.root_position_sigma > 0 || s.root_rotation_sigma > 0)
    d += fmt::format(" root_position_sigma={:g} root_rotation_sigma={:g}", s.root_position_sigma, s.root_rotation_sigma);
  if (s.space == NoiseSpace::Rotation) d += " (on rotations: R exp(e))";
  return d;
}

namespace {

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v;
  do v = Vec3(n(rng), n(rng), n(rng));
  while (v.norm() < 1e-9);
  return v.normalized();
}

// Rotation `delta` (axis-angle) composed with the rotation of the axis-angle vector `v`, returned
// as the axis-angle vector nearest v.
Vec3 compose(const Vec3& v, const Vec3& delta) {
  return axis_angle_near(axis_angle_to_quat(delta) * axis_angle_to_quat(v), v);
}

}  // namespace

NoiseSpace parse_noise_space(const std::string& name) {
  if (name == "axis-angle") return NoiseSpace::AxisAngle;
  if (name == "rotation") return NoiseSpace::Rotation;
  throw std::invalid_argument("expected axis-angle or rotation, found '" + name + "'");
}

std::string noise_space_name(NoiseSpace s) { return s == NoiseSpace::AxisAngle ? "axis-angle" : "rotation"; }

namespace {
NoiseSpace space_of_angles(std::vector<double> angles) {
  if (angles.empty()) return NoiseSpace::AxisAngle;
  std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
  return angles[angles.size() / 2] < M_PI / 6 ? NoiseSpace::AxisAngle : NoiseSpace::Rotation;
}
}  // namespace

NoiseSpace default_noise_space(const std::vector<const Motion*>& clips, const std::vector<int>& joints) {
  std::vector<double> angles;
  for (const Motion* m : clips)
    for (int f = 0; f < m->num_frames(); f += std::max(1, m->num_frames() / 200))
      for (int j : joints) angles.push_back(rotation_angle_between(m->rotation(f, j), Quat::Identity()));
  return space_of_angles(std::move(angles));
}

NoiseSpace default_noise_space(const std::vector<PoseMatrix>& poses) {
  std::vector<double> angles;
  for (const auto& p : poses)
    for (Eigen::Index f = 0; f < p.rows(); f += std::max<Eigen::Index>(1, p.rows() / 200))
      for (Eigen::Index k = 0; k < p.cols() / 3; ++k)
        angles.push_back(rotation_angle_between(axis_angle_to_quat(p.block<1, 3>(f, 3 * k).transpose()), Quat::Identity()));
  return space_of_angles(std::move(angles));
}

void add_noise(PoseMatrix& pose, double fps, const NoiseSpec& s, std::mt19937_64& rng) {
  const int F = static_cast<int>(pose.rows()), C = static_cast<int>(pose.cols());
  if (s.space == NoiseSpace::Rotation && s.kind != NoiseKind::Dropout) {
    // The same draws as the axis-angle noise of a zero pose, applied as R exp([e]x).
    NoiseSpec additive = s;
    additive.space = NoiseSpace::AxisAngle;
    PoseMatrix e = PoseMatrix::Zero(F, C);
    add_noise(e, fps, additive, rng);
    for (int f = 0; f < F; ++f)
      for (int j = 0; j < C / 3; ++j) {
        const Vec3 v = pose.block<1, 3>(f, 3 * j).transpose();
        pose.block<1, 3>(f, 3 * j) = axis_angle_near(axis_angle_to_quat(v) * axis_angle_to_quat(e.block<1, 3>(f, 3 * j).transpose()), v).transpose();
      }
    return;
  }
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  switch (s.kind) {
    case NoiseKind::Gaussian:
      for (int f = 0; f < F; ++f)
        for (int c = 0; c < C; ++c) pose(f, c) += s.sigma * n(rng);
      break;
    case NoiseKind::Correlated: {
      const double tau = std::max(1e-6, s.correlation_time * fps);  // frames
      const int R = static_cast<int>(std::ceil(3 * tau));
      std::vector<double> k(2 * R + 1);
      double norm2 = 0;
      for (int i = -R; i <= R; ++i) {
        k[i + R] = std::exp(-0.5 * i * i / (tau * tau));
        norm2 += k[i + R] * k[i + R];
      }
      for (double& w : k) w /= std::sqrt(norm2);  // unit variance output for unit white noise
      Eigen::MatrixXd white(F + 2 * R, C);
      for (int f = 0; f < F + 2 * R; ++f)
        for (int c = 0; c < C; ++c) white(f, c) = n(rng);
      for (int f = 0; f < F; ++f)
        for (int c = 0; c < C; ++c) {
          double acc = 0;
          for (int i = 0; i <= 2 * R; ++i) acc += k[i] * white(f + i, c);
          pose(f, c) += s.sigma * acc;
        }
      break;
    }
    case NoiseKind::Spikes:
      for (int f = 0; f < F; ++f)
        for (int j = 0; j < C / 3; ++j)
          if (u(rng) < s.spike_probability) {
            const Vec3 v = pose.block<1, 3>(f, 3 * j).transpose();
            pose.block<1, 3>(f, 3 * j) = compose(v, random_unit(rng) * s.spike_magnitude).transpose();
          }
      break;
    case NoiseKind::Dropout: {
      std::uniform_int_distribution<int> len(1, std::max(1, s.dropout_max_frames));
      for (int f = 1; f < F;) {
        if (u(rng) < s.dropout_probability) {
          const int L = len(rng);
          for (int g = f; g < std::min(F, f + L); ++g) pose.row(g) = pose.row(f - 1);
          f += L;
        } else {
          ++f;
        }
      }
      break;
    }
  }
}

void add_root_noise(Motion& m, const NoiseSpec& s, std::mt19937_64& rng) {
  if (s.root_position_sigma <= 0 && s.root_rotation_sigma <= 0) return;
  std::normal_distribution<double> n(0.0, 1.0);
  const int r = motion_root(m);
  for (int f = 0; f < m.num_frames(); ++f) {
    if (s.root_position_sigma > 0) m.translation(f, r) += s.root_position_sigma * Vec3(n(rng), n(rng), n(rng));
    if (s.root_rotation_sigma > 0)
      m.rotation(f, r) = (axis_angle_to_quat(s.root_rotation_sigma * Vec3(n(rng), n(rng), n(rng))) * m.rotation(f, r)).normalized();
  }
}

Motion noisy_motion(const Motion& clean, const std::vector<int>& joints, const NoiseSpec& spec, unsigned long long seed) {
  std::mt19937_64 rng(seed);
  Motion out = clean;
  PoseMatrix p = body_pose(clean, joints);
  add_noise(p, clean.fps(), spec, rng);
  set_body_pose(out, joints, p);
  add_root_noise(out, spec, rng);
  return out;
}

}  // namespace mdn
