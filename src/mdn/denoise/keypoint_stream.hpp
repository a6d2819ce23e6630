// Keypoints in a layout, a frame at a time: a method's stream over the points' coordinates, with
// the feet pinned where asked. What `mdn stream` runs on JSON lines, and what the C API and Python
// open for an engine's or a pose estimator's points. Public header (include/mdn/mdn.hpp).
//
// Contract. A frame is the layout's P points x D coordinates (point-major), NaN where a point is
// missing; `push` and `flush` are the method's stream's (denoise/method.hpp: the estimate of the
// frame pushed `lookahead()` pushes earlier). With `keep_contacts`, each estimate handed out has
// its feet pinned by feet/foot_pin_stream.hpp on the contacts decided on the frames pushed by then:
// no later frame than the method's lookahead, nothing held back longer. A method that does not
// stream, runs at another rate than `fps` or cannot serve the layout, and `keep_contacts` on 2D
// points or a layout without legs, are InputErrors naming the stream when it opens.
#pragma once

#include <memory>
#include <string>

#include "mdn/core/keypoints.hpp"
#include "mdn/denoise/method.hpp"
#include "mdn/feet/foot_rig.hpp"

namespace mdn {

class FootPinStream;

class KeypointStream : public Stream {
 public:
  KeypointStream(const Method& method, std::shared_ptr<const KeypointLayout> layout, double fps, std::string name = "stream",
                 bool keep_contacts = false);
  ~KeypointStream() override;
  int channels() const override { return layout_->num_points() * layout_->dims(); }
  int lookahead() const override { return stream_->lookahead(); }
  bool push(const double* in, double* out) override;
  bool flush(double* out) override;
  void reset() override;

 private:
  const Method& method_;
  std::shared_ptr<const KeypointLayout> layout_;
  double fps_;
  std::string name_;
  FootRig rig_;  // the legs pinned (empty: no pins)
  std::unique_ptr<Stream> stream_;
  std::unique_ptr<FootPinStream> pins_;
  Keypoints frame_;  // one frame, for the pins

  void pin(double* out);
};

}  // namespace mdn
