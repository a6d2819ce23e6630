// mdn noise IN OUT --model NAME ...: add a seeded noise model to the body pose (and optionally the root).
#include <fmt/format.h>

#include "commands.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/noise/noise_model.hpp"
#include "read_options.hpp"

namespace mdn::cli {

void add_noise(CLI::App& app) {
  auto* cmd = app.add_subcommand("noise", "Add noise to a clip's body pose (the paper's i.i.d. axis-angle noise by default)");
  static std::string in, out, model = "gaussian";
  static unsigned long long seed = 0;
  static bool force = false;
  static NoiseSpec spec;
  static std::vector<std::string> joints;
  static ReadFlags flags;
  cmd->add_option("IN", in, "Input .bvh or .npz")->required();
  cmd->add_option("OUT", out, "Output .bvh or .npz")->required();
  cmd->add_option("--model", model, "gaussian | correlated | spikes | dropout")->capture_default_str();
  cmd->add_option("--sigma", spec.sigma, "Standard deviation, radians of axis-angle (gaussian, correlated)")->capture_default_str();
  cmd->add_option("--correlation-time", spec.correlation_time, "Correlated jitter: kernel standard deviation, seconds")->capture_default_str();
  cmd->add_option("--spike-probability", spec.spike_probability, "Spikes: probability per frame and joint")->capture_default_str();
  cmd->add_option("--spike-magnitude", spec.spike_magnitude, "Spikes: rotation angle, radians")->capture_default_str();
  cmd->add_option("--dropout-probability", spec.dropout_probability, "Dropout: probability that a held run starts at a frame")->capture_default_str();
  cmd->add_option("--dropout-max-frames", spec.dropout_max_frames, "Dropout: longest run of held frames")->capture_default_str();
  cmd->add_option("--root-position-sigma", spec.root_position_sigma, "Also jitter the root position (file units)");
  cmd->add_option("--root-rotation-sigma", spec.root_rotation_sigma, "Also jitter the root orientation (radians)");
  cmd->add_option("--joints", joints, "Joints to corrupt (default: the body joints)")->delimiter(',');
  cmd->add_option("--seed", seed, "Random seed")->capture_default_str();
  cmd->add_flag("--force", force, "Allow OUT to be the same file as IN");
  add_read_flags(cmd, flags);
  cmd->callback([] {
    try {
      spec.kind = parse_noise_kind(model);
    } catch (const std::invalid_argument& e) {
      throw InputError("--model", e.what());
    }
    if (!(spec.sigma >= 0)) throw InputError("--sigma", "must be a non-negative number");
    check_output(out, {in}, force);
    Motion m = read_input(in, flags);
    std::vector<int> body;
    if (joints.empty()) {
      body = default_body_joints(m);
    } else {
      std::string missing;
      body = joints_by_name(m.skeleton(), joints, &missing);
      if (body.empty()) throw InputError(in, "has no joint named '" + missing + "'");
    }
    Motion noisy = noisy_motion(m, body, spec, seed);
    write_motion(noisy, out);
    if (!globals().quiet) fmt::print(stderr, "noise: {} on {} joints, {} frames -> {}\n", describe(spec), body.size(), m.num_frames(), out);
  });
}

}  // namespace mdn::cli
