// The learned foot-contact detector: a small temporal convolutional network over the channels of
// feet/contact_features.hpp, one foot point at a time, that says per frame whether the point is
// in contact. It runs without LibTorch; `mdn train-contacts` (train/contact_trainer.hpp) trains
// it and writes the file this reads.
//
// Contract. The file is JSON: {"format": "mdn-contact-net", "version": 1, "channels", "hidden",
// "kernel" (odd), "dilations": [...], "fps", and the weights "in_w" (hidden x channels), "in_b",
// per layer "w" (hidden x hidden x kernel, as torch::nn::Conv1d holds them) and "b", "out_w"
// (hidden), "out_b", and optionally "threshold" (0 where absent)}. The network is x -> in (1x1) ->
// for each layer h += relu(conv_d(h)), with zero padding (kernel - 1) / 2 * d on both sides -> out
// (1x1), a logit per frame; a frame is in contact where its logit is above the threshold (which
// `mdn train-contacts` chooses on its validation windows). An ensemble file (`mdn train-contacts
// --ensemble`) has "channels", "fps" and "threshold" at the top and its networks, each with the
// keys above from "hidden" to "out_b", in "members"; its logit is the mean of theirs.
// `read_contact_net` throws InputError naming the file on a missing, malformed or inconsistent
// file, or one whose channels are not kContactFeatures.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace mdn {

// One network of a detector.
struct ContactNetwork {
  int hidden = 0, kernel = 0;
  std::vector<int> dilations;
  Eigen::MatrixXf in_w;
  Eigen::VectorXf in_b;
  std::vector<std::vector<Eigen::MatrixXf>> layer_w;  // per layer, per tap: hidden x hidden
  std::vector<Eigen::VectorXf> layer_b;
  Eigen::RowVectorXf out_w;
  float out_b = 0;

  /// One logit per frame of `features` (channels x frames).
  Eigen::VectorXf logits(const Eigen::MatrixXf& features) const;
};

struct ContactNet {
  int channels = 0;
  double fps = 30;
  std::vector<ContactNetwork> members;  // one network, or an ensemble
  float threshold = 0;  // a frame is in contact where its logit is above this

  /// One logit per frame of `features` (channels x frames): the mean of the members'.
  Eigen::VectorXf logits(const Eigen::MatrixXf& features) const;
};

ContactNet read_contact_net(const std::string& path);

/// The detector in use, read once: $MDN_CONTACT_DETECTOR where set (a detector of your own from
/// `mdn train-contacts`; InputError when it cannot be read), else the shipped one
/// (contact-detector.json under default_models_dir()); nullptr when there is none.
const ContactNet* shipped_contact_net();

}  // namespace mdn
