// mdn: motion denoising. One subcommand per cmd_<name>.cpp; exit codes 0 ok, 1 failure, 2 bad input.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "commands.hpp"
#include "mdn/io/input_error.hpp"
#include "method_context.hpp"
#ifdef MDN_WITH_TORCH
#include "mdn/learned/register_learned.hpp"
#include "mdn/nn/torch_threads.hpp"
#endif

int main(int argc, char** argv) {
  mdn::cli::Cli cli;
  cli.command_line = mdn::cli::quoted_command_line(argc, argv);
#ifdef MDN_WITH_TORCH
  cli.registry = mdn::standard_registry(mdn::cli::models_dir());
  mdn::set_torch_threads(1);
#else
  cli.registry = mdn::MethodRegistry(mdn::cli::models_dir());
  mdn::register_classical_methods(cli.registry);
#endif
  CLI::App app{"mdn: remove noise and jitter from human motion (BVH, AMASS/SMPL npz)", "mdn"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [&cli] { return mdn::cli::version_text(cli.registry); }, "The version and the shipped models'");
  app.add_flag("-q,--quiet", cli.quiet, "No progress display (also after the subcommand)");
  app.fallthrough();  // subcommands inherit it: a global flag after the subcommand reaches the app
  mdn::cli::add_info(app, cli);
  mdn::cli::add_convert(app, cli);
  mdn::cli::add_noise(app, cli);
  mdn::cli::add_denoise(app, cli);
  mdn::cli::add_eval(app, cli);
  mdn::cli::add_methods(app, cli);
  mdn::cli::add_render(app, cli);
  mdn::cli::add_plot(app, cli);
  mdn::cli::add_report(app, cli);
  mdn::cli::add_demo(app, cli);
  mdn::cli::add_view(app, cli);
  mdn::cli::add_stream(app, cli);
#ifdef MDN_WITH_TORCH
  mdn::cli::add_train_prior(app, cli);
  mdn::cli::add_eval_prior(app, cli);
  mdn::cli::add_train_denoiser(app, cli);
  mdn::cli::add_train_contacts(app, cli);
  mdn::cli::add_ensemble(app, cli);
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
