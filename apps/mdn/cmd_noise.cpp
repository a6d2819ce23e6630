// mdn noise IN OUT --model NAME ...: add a seeded noise model to the body pose (and optionally the root).
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/noise/noise_model.hpp"
#include "read_options.hpp"

namespace mdn::cli {

void add_noise(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("noise", "Add noise to a clip's body pose (the paper's i.i.d. axis-angle noise by default)");
  struct Options {
    std::string in, out, model = "gaussian", space = "auto";
    unsigned long long seed = 0;
    bool force = false;
    NoiseSpec spec;
    std::vector<std::string> joints;
    ReadFlags flags;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("IN", opt->in, "Input .bvh or .npz")->required();
  cmd->add_option("OUT", opt->out, "Output .bvh or .npz")->required();
  cmd->add_option("--model", opt->model, "gaussian | correlated | spikes | dropout")->capture_default_str();
  cmd->add_option("--sigma", opt->spec.sigma, "Standard deviation, radians of axis-angle (gaussian, correlated)")->capture_default_str();
  cmd->add_option("--correlation-time", opt->spec.correlation_time, "Correlated jitter: kernel standard deviation, seconds")->capture_default_str();
  cmd->add_option("--spike-probability", opt->spec.spike_probability, "Spikes: probability per frame and joint")->capture_default_str();
  cmd->add_option("--spike-magnitude", opt->spec.spike_magnitude, "Spikes: rotation angle, radians")->capture_default_str();
  cmd->add_option("--dropout-probability", opt->spec.dropout_probability, "Dropout: probability that a held run starts at a frame")->capture_default_str();
  cmd->add_option("--dropout-max-frames", opt->spec.dropout_max_frames, "Dropout: longest run of held frames")->capture_default_str();
  cmd->add_option("--root-position-sigma", opt->spec.root_position_sigma, "Also jitter the root position (file units)");
  cmd->add_option("--root-rotation-sigma", opt->spec.root_rotation_sigma, "Also jitter the root orientation (radians)");
  cmd->add_option("--space", opt->space, "auto | axis-angle | rotation: add to the axis-angle vectors (the paper's noise) or perturb each rotation as R exp(e) in the joint's own frame; auto: axis-angle on skeletons whose frames are aligned (CMU, SMPL), rotation otherwise (Bandai)")->capture_default_str();
  cmd->add_option("--joints", opt->joints, "Joints to corrupt (default: the body joints)")->delimiter(',');
  cmd->add_option("--seed", opt->seed, "Random seed")->capture_default_str();
  cmd->add_flag("--force", opt->force, "Allow OUT to be the same file as IN");
  add_read_flags(cmd, opt->flags);
  cmd->callback([opt, &cli] {
    try {
      opt->spec.kind = parse_noise_kind(opt->model);
    } catch (const std::invalid_argument& e) {
      throw InputError("--model", e.what());
    }
    if (!(opt->spec.sigma >= 0)) throw InputError("--sigma", "must be a non-negative number");
    check_output(opt->out, {opt->in}, opt->force);
    Motion m = read_input(cli, opt->in, opt->flags);
    std::vector<int> body;
    if (opt->joints.empty()) {
      body = default_body_joints(m);
    } else {
      body = joints_by_name(m.skeleton(), opt->joints, opt->in);
    }
    try {
      opt->spec.space = opt->space == "auto" ? default_noise_space({&m}, body) : parse_noise_space(opt->space);
    } catch (const std::invalid_argument& e) {
      throw InputError("--space", std::string(e.what()) + " (or auto)");
    }
    Motion noisy = noisy_motion(m, body, opt->spec, opt->seed);
    write_motion(noisy, opt->out);
    if (!cli.quiet) fmt::print(stderr, "noise: {} on {} joints, {} frames -> {}\n", describe(opt->spec), body.size(), m.num_frames(), opt->out);
  });
}

}  // namespace mdn::cli
