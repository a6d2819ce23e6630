#include "mdn/denoise/repaired_method.hpp"

#include "mdn/denoise/outlier_repair.hpp"

namespace mdn {

namespace {

class RepairedMethod : public Method {
 public:
  RepairedMethod(std::unique_ptr<const Method> inner, std::string name, bool active)
      : inner_(std::move(inner)), name_(std::move(name)), active_(active), req_(inner_->requirements()) {
    if (active_) req_.lookahead = -1;
  }
  std::string name() const override { return name_; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  void run(const TrackView& in, TrackSpan out, const TrackInfo& info) const override {
    if (repairs(info)) {
      out = inner_->denoise(repaired(Track(in), info), info);
      return;
    }
    inner_->denoise(in, out, info);
  }
  Track run_track(const Track& in, const TrackInfo& info) const override {
    return repairs(info) ? inner_->denoise(repaired(in, info), info) : inner_->denoise(in, info);
  }
  std::unique_ptr<Stream> make_stream(const TrackInfo& info, int channels) const override { return inner_->open_stream(info, channels); }

 private:
  bool repairs(const TrackInfo& info) const { return active_ && info.kind == TrackKind::BodyPose; }
  static Track repaired(Track pose, const TrackInfo& info) {
    repair_pose_outliers(pose, info.fps);
    return pose;
  }

  std::unique_ptr<const Method> inner_;
  std::string name_;
  bool active_;
  MethodRequirements req_;
};

}  // namespace

std::unique_ptr<const Method> with_outlier_repair(std::unique_ptr<const Method> inner, std::string name, bool active) {
  return std::make_unique<RepairedMethod>(std::move(inner), std::move(name), active);
}

}  // namespace mdn
