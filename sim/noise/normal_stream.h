// NormalStream: the standard normal numbers of std::normal_distribution on std::mt19937_64 with a
// given seed, drawn ahead by a thread of its own. A sensor's or a muscle's noise does not depend on
// the simulation, so the 1 kHz loop only takes the next number: the same numbers in the same order
// as drawing them in the loop (tests/sim/test_normal_stream.cc), without the ~21 ns a draw costs
// there. The drawer fills blocks of kDraws numbers in a ring of kBlocks and stays at most a ring
// ahead: memory is bounded. The thread starts at the first draw, so unused noise costs nothing.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

namespace mocaman {

class NormalStream {
 public:
  static constexpr int kDraws = 1024;
  static constexpr int kBlocks = 4;

  explicit NormalStream(uint64_t seed);
  ~NormalStream();  // stops the drawer
  NormalStream(const NormalStream&) = delete;
  NormalStream& operator=(const NormalStream&) = delete;

  double next() {
    if (pos_ == kDraws) takeBlock();
    return current_[pos_++];
  }

 private:
  void takeBlock();  // hands the block just used back to the drawer and waits for the next one
  void drawerLoop();
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<double> blocks_[kBlocks];
  const double* current_ = nullptr;
  int pos_ = kDraws;  // past the end: the first next() takes the first block
  int taken_ = -1;    // the block the loop reads, -1 before the first
  std::mutex mu_;
  std::condition_variable cv_;
  int filled_ = 0;  // blocks drawn and not yet taken, from next_take_ on
  int next_take_ = 0;
  bool done_ = false;
  std::thread drawer_;
};

}  // namespace mocaman
