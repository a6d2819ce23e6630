// One `mdn denoise` job: read one clip (a motion, or a keypoint track), denoise it with the given
// method or the clip's default, write the result atomically. The one-file command and the batch
// run (denoise_batch.hpp) both go through `denoise_file`, so a file gives the same bytes either way.
//
// Contract. `MethodPicker` makes the `--method` given (at construction, so a bad method fails
// before any file is read) or, per clip, the default of denoise/default_method.hpp, each default
// made once; it is thread-safe and the methods it hands out are shared (const, see method.hpp).
// `denoise_file` throws InputError for bad input (nothing is written then) and prints nothing:
// the reader's warnings come back in the report.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mdn/core/clip.hpp"
#include "mdn/feet/keep_contacts.hpp"
#include "method_context.hpp"
#include "read_options.hpp"

namespace mdn::cli {

struct DenoiseFlags {
  std::string method;
  bool keep_root = false, keep_contacts = false;
  std::vector<std::string> joints, feet;
  ReadFlags read;
  ModelFlags models;
};

class MethodPicker {
 public:
  MethodPicker(const Cli& cli, const DenoiseFlags& flags);
  /// The method for `clip`; `why` gets " (default: reason)" for a default, else "".
  const Method& get(const Clip& clip, std::string* why);

 private:
  const Cli& cli_;
  const ModelFlags& models_;
  std::unique_ptr<const Method> given_;
  std::mutex mu_;
  std::vector<std::pair<std::string, std::unique_ptr<const Method>>> defaults_;
};

struct DenoiseFileReport {
  std::string method;    // its name, with " (default: reason)" for a default
  std::string what;      // "54 joints" or "17 3D points (h36m-17)"
  long frames = 0;
  double seconds = 0;    // denoising alone
  std::optional<KeepContactsReport> pins;  // with --keep-contacts: what the pins did
  std::vector<std::string> warnings;
};

/// What the pins did, in one line for the terminal.
std::string pins_line(const KeepContactsReport& pins);

DenoiseFileReport denoise_file(const DenoiseFlags& flags, MethodPicker& methods, const std::string& in, const std::string& out);

}  // namespace mdn::cli
