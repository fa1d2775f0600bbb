// The exit-code contract of every mocaman command, and the run status written beside it.
#pragma once

namespace mocaman {

constexpr int kExitOk = 0;                 // ran and met the scenario's expectations
constexpr int kExitExpectationFailed = 1;  // ran, an expectation failed
constexpr int kExitBadInput = 2;           // bad input: nothing was written
constexpr int kExitRunFailed = 3;          // the run failed (diverged, reflex): partial results kept
constexpr int kExitSystemError = 4;        // the system failed (disk full, I/O error): earlier results kept
constexpr int kExitSignalBase = 128;       // stopped by signal N (SIGINT, SIGTERM): exit 128 + N

// "ok", "expectation_failed", "interrupted" or "failed" (metrics.json `status`, sweep rows).
inline const char* statusName(int exit_code) {
  if (exit_code > kExitSignalBase) return "interrupted";
  return exit_code == kExitOk ? "ok" : exit_code == kExitExpectationFailed ? "expectation_failed" : "failed";
}

}  // namespace mocaman
