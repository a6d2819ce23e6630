// mdn: motion denoising. One subcommand per cmd_<name>.cpp; exit codes 0 ok, 1 failure, 2 bad input.
#include <cstdio>
#include <exception>

#include "command_line.hpp"
#include "commands.hpp"
#include "mdn/denoise/registry.hpp"
#include "mdn/io/input_error.hpp"
#ifdef MDN_WITH_TORCH
#include "mdn/learned/register_learned.hpp"
#include "mdn/nn/torch_threads.hpp"
#endif

namespace mdn::cli {
Globals& globals() {
  static Globals g;
  return g;
}
}  // namespace mdn::cli

int main(int argc, char** argv) {
  CLI::App app{"mdn: remove noise and jitter from human motion (BVH, AMASS/SMPL npz)", "mdn"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(MDN_VERSION));
  app.add_flag("-q,--quiet", mdn::cli::globals().quiet, "No progress display");
  mdn::cli::add_info(app);
  mdn::cli::add_convert(app);
  mdn::cli::add_noise(app);
  mdn::cli::add_denoise(app);
  mdn::cli::add_eval(app);
  mdn::cli::add_methods(app);
  mdn::cli::add_render(app);
  mdn::cli::add_plot(app);
  mdn::cli::add_report(app);
  mdn::cli::add_demo(app);
#ifdef MDN_WITH_TORCH
  mdn::cli::add_train_prior(app);
  mdn::cli::add_eval_prior(app);
  mdn::cli::add_train_denoiser(app);
  mdn::cli::add_ensemble(app);
#endif
  mdn::cli::remember_command_line(argc, argv);
#ifdef MDN_WITH_TORCH
  mdn::register_learned_methods(mdn::method_registry());
  mdn::set_torch_threads(1);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const mdn::InputError& e) {
    std::fprintf(stderr, "mdn: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mdn: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
