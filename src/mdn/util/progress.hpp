// Progress display for long work: a bar with rate and ETA on stderr, redrawn in place, only when
// stderr is a terminal and the display is not quiet. `log` lines (one per epoch, say) are printed
// whenever the display is not quiet, terminal or not, so that a log file shows the history.
#pragma once

#include <chrono>
#include <string>

namespace mdn {

class Progress {
 public:
  Progress(std::string label, long total, bool quiet);
  ~Progress();
  /// Sets the count done so far (absolute) and the text shown after the bar.
  void update(long done, const std::string& status = "");
  /// A full line, above the bar.
  void log(const std::string& line);
  void finish();
  double elapsed_s() const;
  /// Seconds left at the current rate, or -1 when unknown.
  double eta_s() const;
  static std::string format_duration(double seconds);

 private:
  void draw();
  std::string label_;
  long total_;
  long done_ = 0;
  long start_done_ = -1;
  bool quiet_;
  bool tty_;
  bool drawn_ = false;
  std::string status_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace mdn
