// NormalStream: the standard normal numbers of std::normal_distribution on std::mt19937_64 with a
// given seed, drawn ahead by a thread of its own. A sensor's or a muscle's noise does not depend on
// the simulation, so the 1 kHz loop only takes the next number: the same numbers in the same order
// as drawing them in the loop (tests/sim/test_normal_stream.cc), without the ~21 ns a draw costs
// there. The drawer fills blocks of kDraws numbers in a ring of kBlocks and stays at most a ring
// ahead: memory is bounded. It sleeps until half the ring is free, so the loop wakes it once per
// kBlocks / 2 blocks, not per block. The thread starts at the first draw: unused noise costs nothing.
// With drawing ahead switched off (setDrawAhead(false), `mocaman sweep --threads-per-run 1`) a
// stream made afterwards draws each block in the caller's thread: the same numbers, no thread.
#pragma once
#include <cstdint>
#include <random>
#include <thread>
#include <vector>

#include "sim/concurrency/block_ring.h"

namespace mocaman {

class NormalStream {
 public:
  static constexpr int kDraws = 1024;
  static constexpr int kBlocks = 8;

  explicit NormalStream(uint64_t seed);
  ~NormalStream();  // stops the drawer
  NormalStream(const NormalStream&) = delete;
  NormalStream& operator=(const NormalStream&) = delete;

  // Process-wide, for the streams constructed after the call (default: on).
  static void setDrawAhead(bool on);

  double next() {
    if (pos_ == kDraws) takeBlock();
    return current_[pos_++];
  }

 private:
  void takeBlock();  // hands the block just used back to the drawer and takes the next one
  void drawerLoop();
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<double> blocks_[kBlocks];
  const double* current_ = nullptr;
  int pos_ = kDraws;  // past the end: the first next() takes the first block
  BlockRing ring_{kBlocks, kBlocks / 2, 1};
  std::thread drawer_;
  const bool ahead_;
};

}  // namespace mocaman
