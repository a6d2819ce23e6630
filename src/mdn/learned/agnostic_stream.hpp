// The skeleton-agnostic denoiser as a stream: a graph model trained for streams (`mdn
// train-denoiser --arch graph --stream`, nn/agnostic_net.hpp's stream_lookahead) run a frame at a
// time on the body joints of any skeleton, at the model's rate.
//
// Contract. The method declares `lookahead` frames L and reads its model at l = min(L, the
// model's stream_lookahead): each push puts the frame at the end of a window of the model's T
// frames (before T frames have come, the first frame repeated in front, as the model was trained
// to expect), and the estimate of the frame pushed l calls earlier is the network's at the
// window's position T - 1 - l, handed out L - l pushes later. `flush` reads the frames still
// within the last window at its later positions. State: the last T frames and the L - l
// estimates held back, bounded. A missing value (NaN) holds the channel's last value (zero
// before any). The offline run is the stream run, so a file denoised offline and streamed gives
// the same numbers. A track without its skeleton and body joints (TrackInfo) is an InputError.
//
// "mdn-agnostic-stream" runs the shipped models/mdn-agnostic-stream.pt, or the --model given;
// "neural" with such a model file runs it at its largest lookahead.
#pragma once

#include <memory>
#include <string>

#include "mdn/denoise/method.hpp"
#include "mdn/nn/agnostic_model.hpp"

namespace mdn {

/// InputError naming the model unless it was trained for streams.
std::unique_ptr<Method> make_agnostic_stream_method(std::string name, std::shared_ptr<const AgnosticModel> model, int lookahead,
                                                    const std::string& model_path);

}  // namespace mdn
