// Progress of a long command: "runs 120 / 400, 31 s elapsed, ETA 74 s". On a terminal a live line
// redrawn in place; without one (a batch job's log) a plain line at a fixed interval, at the first
// completion after each interval has passed, and one at the end. Not thread-safe: callers hold
// their own lock.
#pragma once
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace mocaman {

std::string progressText(size_t done, size_t total, double elapsed_s);

class ProgressLine {
 public:
  // live: redraw on a terminal; every_s > 0: plain lines at this interval (live wins when both).
  ProgressLine(size_t total, bool live, double every_s, std::FILE* out = stderr);
  void done(size_t n);
  void finish();

 private:
  double elapsed() const;
  size_t total_, last_ = 0;
  bool live_;
  double every_s_, next_line_s_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace mocaman
