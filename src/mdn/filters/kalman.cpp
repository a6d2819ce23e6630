#include "mdn/filters/kalman.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mdn {

namespace {

using Mat = Eigen::Matrix3d;
using Vec = Eigen::Vector3d;

// One step of one channel: the predicted and the filtered state and covariance.
struct Step {
  Vec xp, xf;
  Mat Pp, Pf;
};

}  // namespace

struct KalmanLagState::Impl {
  int n;  // state size: 2 (cv) or 3 (ca); unused rows and columns stay zero
  Mat F, Q;
  int lookahead;
  // Per channel: the frame of the first value seen (-1: none yet), and a ring of the last
  // lookahead + 1 steps.
  std::vector<long> first;
  std::vector<std::vector<Step>> ring;
  long pushed = 0;    // frames pushed
  long handed = 0;    // frames handed out
  Impl(int channels, double fps, KalmanModel model, double q, int lag) : lookahead(lag) {
    const double dt = 1.0 / fps;
    n = model == KalmanModel::ConstantVelocity ? 2 : 3;
    F.setZero();
    Q.setZero();
    if (n == 2) {
      F.topLeftCorner<2, 2>() << 1, dt, 0, 1;
      Q.topLeftCorner<2, 2>() << dt * dt * dt / 3, dt * dt / 2, dt * dt / 2, dt;
    } else {
      F << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
      Q << std::pow(dt, 5) / 20, std::pow(dt, 4) / 8, std::pow(dt, 3) / 6, std::pow(dt, 4) / 8, std::pow(dt, 3) / 3, dt * dt / 2,
          std::pow(dt, 3) / 6, dt * dt / 2, dt;
    }
    Q *= q;
    first.assign(channels, -1);
    ring.assign(channels, std::vector<Step>(lag + 1));
  }
  Step& at(int c, long frame) { return ring[c][frame % (lookahead + 1)]; }

  void filter(int c, long t, double z) {
    Step& s = at(c, t);
    if (first[c] < 0) {
      if (std::isnan(z)) return;
      first[c] = t;
      s.xp.setZero();
      s.xp[0] = z;
      s.Pp.setZero();
      s.Pp.topLeftCorner(n, n).diagonal().setConstant(1e6);
      s.Pp(0, 0) = 1;
    } else {
      const Step& prev = at(c, t - 1);
      s.xp = F * prev.xf;
      s.Pp = F * prev.Pf * F.transpose() + Q;
    }
    s.xf = s.xp;
    s.Pf = s.Pp;
    if (std::isnan(z)) return;
    const double S = s.Pp(0, 0) + 1.0;
    const Vec K = s.Pp.col(0) / S;
    s.xf = s.xp + K * (z - s.xp[0]);
    s.Pf = s.Pp - K * s.Pp.row(0);
  }

  // The smoothed value of frame k of channel c, given the frames up to `last`.
  double smoothed(int c, long k, long last) {
    if (first[c] < 0 || k < first[c]) return std::numeric_limits<double>::quiet_NaN();
    Vec xs = at(c, last).xf;
    for (long j = last - 1; j >= k; --j) {
      const Step& s = at(c, j);
      const Step& next = at(c, j + 1);
      Mat C = Mat::Zero();
      if (n == 2)
        C.topLeftCorner<2, 2>() = s.Pf.topLeftCorner<2, 2>() * F.topLeftCorner<2, 2>().transpose() * next.Pp.topLeftCorner<2, 2>().inverse();
      else
        C = s.Pf * F.transpose() * next.Pp.inverse();
      xs = s.xf + C * (xs - next.xp);
    }
    return xs[0];
  }
};

KalmanLagState::KalmanLagState(int channels, double fps, KalmanModel model, double q, int lookahead)
    : channels_(channels), lookahead_(lookahead), impl_(nullptr) {
  if (channels < 1) throw std::invalid_argument("kalman: at least one channel");
  if (!(fps > 0) || !(q > 0)) throw std::invalid_argument("kalman: the frame rate and q must be positive");
  if (lookahead < 0) throw std::invalid_argument("kalman: lookahead must be 0 or more");
  impl_ = new Impl(channels, fps, model, q, lookahead);
}

KalmanLagState::~KalmanLagState() { delete impl_; }
KalmanLagState::KalmanLagState(KalmanLagState&& o) noexcept : channels_(o.channels_), lookahead_(o.lookahead_), impl_(o.impl_) { o.impl_ = nullptr; }

bool KalmanLagState::push(const double* x, double* y) {
  Impl& s = *impl_;
  const long t = s.pushed++;
  for (int c = 0; c < channels_; ++c) s.filter(c, t, x[c]);
  if (t < lookahead_) return false;
  const long k = s.handed++;
  for (int c = 0; c < channels_; ++c) y[c] = s.smoothed(c, k, t);
  return true;
}

bool KalmanLagState::flush(double* y) {
  Impl& s = *impl_;
  if (s.handed >= s.pushed) return false;
  const long k = s.handed++;
  for (int c = 0; c < channels_; ++c) y[c] = s.smoothed(c, k, s.pushed - 1);
  return true;
}

void KalmanLagState::reset() {
  Impl& s = *impl_;
  s.first.assign(channels_, -1);
  s.pushed = s.handed = 0;
}

}  // namespace mdn
