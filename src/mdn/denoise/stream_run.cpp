#include "mdn/denoise/stream_run.hpp"

#include <vector>

#include "mdn/io/input_error.hpp"

namespace mdn {

void push_frames(Stream& stream, const std::string& method, const TrackView& in, TrackSpan out, const std::string& name) {
  const Eigen::Index F = in.rows(), C = in.cols();
  const int lookahead = stream.lookahead();
  std::vector<double> frame(C), estimate(C);
  Eigen::Index next = 0;
  const auto late = [&](Eigen::Index frame_index) {
    return InputError(name, method + " declares a lookahead of " + std::to_string(lookahead) + " frames but frame " +
                                std::to_string(frame_index) + " was not handed out " + std::to_string(lookahead) +
                                " frames after it arrived: its estimate could use later frames");
  };
  for (Eigen::Index t = 0; t < F; ++t) {
    for (Eigen::Index c = 0; c < C; ++c) frame[c] = in(t, c);
    if (stream.push(frame.data(), estimate.data())) {
      if (next > t - lookahead)
        throw InputError(name, method + " handed out frame " + std::to_string(next) + " before its lookahead of " + std::to_string(lookahead) +
                                   " frames had arrived");
      out.row(next++) = Eigen::Map<const Eigen::RowVectorXd>(estimate.data(), C);
    }
    if (t >= lookahead && next != t + 1 - lookahead) throw late(t - lookahead);
  }
  while (next < F && stream.flush(estimate.data())) out.row(next++) = Eigen::Map<const Eigen::RowVectorXd>(estimate.data(), C);
  if (next != F) throw late(next);
}

Track run_as_stream(const Method& method, const TrackView& in, const TrackInfo& info) {
  const auto stream = method.open_stream(info, static_cast<int>(in.cols()));
  const int lookahead = method.requirements().lookahead;
  if (stream->lookahead() != lookahead)
    throw InputError(info.name, method.name() + ": its stream's lookahead (" + std::to_string(stream->lookahead()) +
                                    ") is not the one the method declares (" + std::to_string(lookahead) + ")");
  Track out(in.rows(), in.cols());
  push_frames(*stream, method.name(), in, span_of(out), info.name);
  return out;
}

}  // namespace mdn
