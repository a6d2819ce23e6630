// Atomic output: write to a temporary file beside the destination, then rename it into place, so
// that a kill at any moment leaves either the old file or the complete new one, never a partial
// file. `ensure_writable_output` refuses to overwrite an input path unless forced.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace mdn {

/// A temporary path beside `destination`; removed on destruction unless `commit()` renamed it.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::string destination);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  const std::string& temp_path() const { return temp_; }
  const std::string& destination() const { return destination_; }
  /// fsyncs the temporary file and renames it over the destination.
  void commit();

 private:
  std::string destination_;
  std::string temp_;
  bool committed_ = false;
};

/// Removes the temporary files that AtomicOutputs for `destinations` left behind when their process
/// was killed; for a caller that alone writes those destinations (a batch resuming its own files).
void remove_stale_temporaries(const std::vector<std::string>& destinations);

/// Writes `content` produced by `fill` to `path` atomically (text or binary).
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill);
void write_file_atomically(const std::string& path, const std::string& bytes);

/// Throws InputError when `output` names the same file as one of `inputs` (unless `force`), or
/// when its directory does not exist.
void ensure_writable_output(const std::string& output, const std::vector<std::string>& inputs, bool force);

/// Whole file into memory; InputError when missing, unreadable or larger than `max_bytes`.
std::string read_file(const std::string& path, unsigned long long max_bytes);

}  // namespace mdn
