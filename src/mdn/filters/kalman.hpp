// A Kalman filter per channel with a constant-velocity or constant-acceleration model, and its
// fixed-lag smoother: the estimate of frame t uses the frames up to t + lookahead and no later
// (lookahead 0: the causal filter). Time is in seconds (1 / fps per frame).
//
// Contract. The model is x_{t+1} = F x_t + w, z_t = x_t[0] + v, with v of variance 1 and w the
// discretised white acceleration (cv) or white jerk (ca) of spectral density `q`: only q's ratio to
// the measurement variance shapes the estimate, so one q serves any unit (radians, mm, pixels).
// The first value seen starts the state at (z, 0[, 0]) with a wide prior on the derivatives.
// A missing value (NaN) is a prediction step without an update; a channel that has seen no
// value gives NaN, and so do the frames before its first value. The estimate of frame t is the Rauch-Tung-Striebel smoother run over the
// frames up to min(t + lookahead, the last frame pushed): `push` hands it out once frame
// t + lookahead is in, `flush` hands out the last `lookahead` frames. State is bounded (the last
// lookahead + 1 steps). The offline run is this state over the track.
#pragma once

#include <vector>

namespace mdn {

enum class KalmanModel { ConstantVelocity, ConstantAcceleration };

class KalmanLagState {
 public:
  KalmanLagState(int channels, double fps, KalmanModel model, double q, int lookahead);
  ~KalmanLagState();
  KalmanLagState(KalmanLagState&&) noexcept;
  int channels() const { return channels_; }
  int lookahead() const { return lookahead_; }
  /// x: `channels()` values. Writes the estimate of the frame pushed `lookahead()` calls ago to y
  /// and returns true once there is one.
  bool push(const double* x, double* y);
  bool flush(double* y);
  void reset();

 private:
  struct Impl;
  int channels_, lookahead_;
  Impl* impl_;
};

}  // namespace mdn
