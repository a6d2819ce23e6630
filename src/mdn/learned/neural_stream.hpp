// The learned streaming denoiser as a method: a trained "gru-stream" model (nn/denoiser_nets.hpp)
// run one frame per push on its model's body joints and rate.
//
// Contract. The method declares `lookahead` frames, at least the model's own: a model trained
// for fewer frames serves a larger lookahead by holding its estimates back the difference (the
// estimate uses less than it may, never more). Each stream keeps, per member of the model, the
// GRU state, and the model's lookahead + 1 last frames (the bases its corrections are added to):
// bounded state. A missing value (NaN) holds the channel's last value (the model's mean pose before
// any is seen); `flush` hands out the frames still held from the last step's later corrections,
// then the held-back ones. The offline run is the stream run (Method's default), so a file
// denoised offline and streamed gives the same numbers. A push computes in Eigen, from weights
// the method copies out of the network once (the network's own arithmetic, in doubles): small
// products that LibTorch would spend most of its time dispatching.
//
// "mdn-stream" picks, among the shipped models `mdn-stream-L<k>.pt`, the one with the largest
// k <= lookahead; "neural" with a gru-stream model file runs it at its own lookahead.
#pragma once

#include <memory>
#include <string>

#include "mdn/denoise/method.hpp"
#include "mdn/nn/denoiser_model.hpp"

namespace mdn {

/// InputError naming the model unless it is a gru-stream model, or `lookahead` is below its own.
std::unique_ptr<Method> make_neural_stream_method(std::string name, std::shared_ptr<const DenoiserModel> model, int lookahead);

/// The shipped streaming models' lookaheads found in `models_dir`, ascending.
std::vector<int> shipped_stream_lookaheads(const std::string& models_dir);
std::string stream_model_file(int lookahead);

}  // namespace mdn
