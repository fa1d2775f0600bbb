// The person's inputs of an interactive session as a log keyed by tick index (not wall time), and
// their replay: `human: {kind: recorded, input_log: inputs.csv}` makes `mocaman run` put the same
// external hand (external_hand.h) on the handle at the same ticks, so the run reproduces the session byte for byte.
//
// inputs.csv: a header, then one row per change, "tick,fx,fy,fz,mx,my,mz,buttons,spray" (N, Nm,
// world frame; buttons as four 0/1 digits, button 1 first; spray 0/1), each row holding until the next;
// numbers in 17 significant digits, which read back to the same doubles. The last row is
// "tick,end": the session's length in ticks.
#pragma once
#include <string>
#include <vector>

#include "sim/human/external_hand.h"

namespace mocaman {

// Bit for bit (the log keeps only changes).
bool sameInput(const ExternalHandInput& a, const ExternalHandInput& b);

struct InputLogRow {
  long tick = 0;
  ExternalHandInput in;
};

// Collects the inputs tick by tick (only changes are kept).
class InputLogWriter {
 public:
  void record(long tick, const ExternalHandInput& in);
  // The log's text, ended at `end_tick` (the number of ticks run).
  std::string text(long end_tick) const;
  size_t rows() const { return rows_.size(); }

 private:
  std::vector<InputLogRow> rows_;
};

class RecordedHand {
 public:
  // Throws ConfigError naming the file and line of a malformed row.
  explicit RecordedHand(const std::string& path);
  ExternalHandInput input(long tick);  // ticks in increasing order
  bool endsBefore(long tick) const { return tick >= end_tick_; }
  long endTick() const { return end_tick_; }

 private:
  std::vector<InputLogRow> rows_;
  size_t next_ = 0;
  ExternalHandInput current_;
  long end_tick_ = 0;
};

}  // namespace mocaman
