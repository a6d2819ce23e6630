#include "mdn/util/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace mdn {

Progress::Progress(std::string label, long total, bool quiet)
    : label_(std::move(label)), total_(total), quiet_(quiet), tty_(::isatty(2) != 0) {
  start_ = std::chrono::steady_clock::now();
  last_draw_ = start_ - std::chrono::seconds(1);
}

Progress::~Progress() { finish(); }

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double Progress::eta_s() const {
  const long base = start_done_ < 0 ? 0 : start_done_;
  if (done_ <= base || total_ <= 0) return -1;
  const double rate = (done_ - base) / std::max(1e-9, elapsed_s());
  return (total_ - done_) / rate;
}

std::string Progress::format_duration(double s) {
  if (s < 0 || !std::isfinite(s)) return "?";
  char buf[32];
  const long t = static_cast<long>(std::lround(s));
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

void Progress::update(long done, const std::string& status) {
  if (start_done_ < 0) {
    start_done_ = done;  // a resumed run: the rate counts only this run's work
    start_ = std::chrono::steady_clock::now();
  }
  done_ = done;
  status_ = status;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ > std::chrono::milliseconds(200) || done == total_) {
    last_draw_ = now;
    draw();
  }
}

void Progress::draw() {
  if (quiet_ || !tty_) return;
  const int width = 24;
  const double frac = total_ > 0 ? std::min(1.0, static_cast<double>(done_) / total_) : 0.0;
  const int fill = static_cast<int>(frac * width);
  std::string bar(fill, '#');
  bar += std::string(width - fill, '.');
  std::fprintf(stderr, "\r\033[K%s [%s] %ld/%ld  %s  elapsed %s  ETA %s", label_.c_str(), bar.c_str(), done_, total_,
               status_.c_str(), format_duration(elapsed_s()).c_str(), format_duration(eta_s()).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::log(const std::string& line) {
  if (quiet_) return;
  if (tty_ && drawn_) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
  if (tty_ && drawn_) draw();
}

void Progress::finish() {
  if (quiet_ || !tty_ || !drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace mdn
