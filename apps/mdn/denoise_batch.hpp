// `mdn denoise IN... OUT` over many files: folders (their trees mirrored under OUT), globs and
// lists of files (io/file_batch.hpp), run on `jobs` threads, each file through `denoise_file` so
// that it gets the bytes a one-file run writes.
//
// Contract. An output that exists already is skipped (outputs are written atomically, so an
// existing one is complete): a killed run, started again, does only the rest; `redo` denoises
// those again. One progress bar with an ETA counts the files (stderr, when it is a terminal); a
// failed file is logged in one line and the others go on. At the end a summary (counts, frames,
// time, each file's status, method and frames, each failure's message and each reader warning)
// is written atomically as JSON to `summary` (default OUT/denoise-summary.json, or
// OUT/denoise-summary-K-of-N.json for a shard) and a line goes to stderr; any failure then makes
// the command exit 2.
#pragma once

#include <string>
#include <vector>

#include "denoise_file.hpp"

namespace mdn::cli {

struct BatchFlags {
  int jobs = 1;
  std::string shard;  // "K/N"; empty: every file
  std::vector<std::string> extensions = {"bvh", "npz", "npy"};
  bool redo = false;
  std::string summary;
};

void run_denoise_batch(const Cli& cli, const DenoiseFlags& flags, const BatchFlags& batch, const std::vector<std::string>& inputs,
                       const std::string& out_dir);

}  // namespace mdn::cli
