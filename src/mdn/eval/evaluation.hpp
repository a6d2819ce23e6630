// `mdn eval` as a library call: load the splits, build the validation and test window sets of a
// protocol, choose each grid method's parameters on validation, measure every method on test
// (or, with `split` "validation", on validation),
// and render the results (markdown table in the shape of the paper's section 6, JSON, CSV).
//
// Protocols: "paper" = 100 windows of 60 frames, i.i.d. Gaussian sigma 0.1; "extended" = the
// paper's table at sigma 0.02, 0.05, 0.1, 0.2 and one table per other noise model. Parameters
// are chosen on validation by the lowest MSE (mean of MSE and MPJPE ranks would reward a filter
// for one metric's scale; MSE is the paper's headline metric and is what the tables lead with).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mdn/denoise/registry.hpp"
#include "mdn/eval/protocol.hpp"

namespace mdn {

struct EvalTable {
  std::string title;
  WindowSetSpec spec;
  std::vector<MethodRow> rows;
  std::string tune_metric = "mse";
  std::string split = "test";
  bool has_feet = false;    // the skeleton has legs: foot columns (docs/feet.md)
  FootMetrics clean_feet;   // the clean windows' own
  ContactAgreement contacts;  // detected on the noisy windows vs on the clean ones
};

struct EvalOptions {
  std::string data;
  std::string protocol = "paper";
  std::vector<std::string> methods;
  unsigned long long seed = 0;
  int windows = 100;
  int length = 60;
  const MethodRegistry* registry = nullptr;  // where the method names are made (required)
  MethodContext context;
  bool quiet = false;
  std::string tune_metric = "mse";
  int tune_windows = 0;  // validation windows of the grid search (0: as many as the test table)
  /// "test", or "validation" to choose among trained models without looking at test: every
  /// method is then measured on the validation windows, the very windows the grid methods were
  /// tuned on (when tune_windows is 0), which favours the tuned filters.
  std::string split = "test";
  /// "auto" (noise/noise_model.hpp's default_noise_space on the training clips: axis-angle on CMU,
  /// rotation on Bandai), "axis-angle" or "rotation".
  std::string noise_space = "auto";
  /// Each method also measured with its output's feet pinned (feet/keep_contacts.hpp) on the
  /// contacts detected on the noisy window: a second row "METHOD +keep-contacts", with the
  /// parameters chosen for the first.
  bool keep_contacts = false;
  /// >= 0: the streaming evaluation at this lookahead: every method is fed one frame at a time
  /// (denoise/stream_run.hpp), so that frame t's estimate uses the frames up to t + lookahead
  /// only; methods with a `lookahead` parameter get this one (on the grid too), methods that do
  /// not stream or need a longer lookahead are refused.
  int lookahead = -1;
};

/// The clips of a data folder by the PROTOCOL.md subject split, prepared as the dataset prepares
/// them, and the body joints every table measures (the moving joints of the training clips, of
/// the test clips when there are none). InputError when the test split, or the validation split
/// where `with_validation`, is empty; validation is left unloaded otherwise.
struct SplitClips {
  std::vector<DatasetClip> train, validation, test;
  std::vector<int> joints;
};
SplitClips load_split_clips(const std::string& data, bool with_validation, bool quiet);

/// The noise space of a dataset's tables: `choice` unless "auto", else the training clips' default.
NoiseSpace evaluation_noise_space(const SplitClips& clips, const std::string& choice);

std::vector<WindowSetSpec> protocol_specs(const std::string& protocol, unsigned long long seed, int windows, int length,
                                          std::vector<std::string>* titles);

/// Runs the evaluation. `progress` (may be empty) gets one line per finished method.
std::vector<EvalTable> run_evaluation(const EvalOptions& options);

std::string markdown_table(const EvalTable& t);
nlohmann::json tables_json(const std::vector<EvalTable>& tables, const EvalOptions& o);
std::string tables_csv(const std::vector<EvalTable>& tables);

}  // namespace mdn
