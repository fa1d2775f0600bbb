#include "sim/sweep/progress_line.h"

#include <cmath>

namespace mocaman {

std::string progressText(size_t done, size_t total, double elapsed_s) {
  char buf[128];
  if (done == 0) {
    std::snprintf(buf, sizeof buf, "runs 0 / %zu, %.0f s elapsed", total, elapsed_s);
  } else {
    const double eta_s = elapsed_s / static_cast<double>(done) * static_cast<double>(total - done);
    std::snprintf(buf, sizeof buf, "runs %zu / %zu, %.0f s elapsed, ETA %.0f s", done, total, elapsed_s, eta_s);
  }
  return buf;
}

ProgressLine::ProgressLine(size_t total, bool live, double every_s, std::FILE* out)
    : total_(total), live_(live), every_s_(live ? 0.0 : every_s), next_line_s_(every_s_), out_(out) {}

double ProgressLine::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void ProgressLine::done(size_t n) {
  last_ = n;
  const double el = elapsed();
  if (live_) {
    std::fprintf(out_, "\r  %s ", progressText(n, total_, el).c_str());
  } else if (every_s_ > 0.0 && el >= next_line_s_ && n < total_) {
    std::fprintf(out_, "%s\n", progressText(n, total_, el).c_str());
    next_line_s_ = (std::floor(el / every_s_) + 1.0) * every_s_;  // the next multiple of the interval
  } else {
    return;
  }
  std::fflush(out_);
}

void ProgressLine::finish() {
  if (live_) {
    std::fprintf(out_, "\n");
  } else if (every_s_ > 0.0) {
    std::fprintf(out_, "%s\n", progressText(last_, total_, elapsed()).c_str());
  } else {
    return;
  }
  std::fflush(out_);
}

}  // namespace mocaman
