#include "sim/noise/normal_stream.h"

namespace mocaman {

NormalStream::NormalStream(uint64_t seed) : engine_(seed) {
  for (std::vector<double>& b : blocks_) b.resize(kDraws);
}

NormalStream::~NormalStream() {
  if (!drawer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mu_);
    done_ = true;
  }
  cv_.notify_all();
  drawer_.join();
}

void NormalStream::takeBlock() {
  if (!drawer_.joinable()) drawer_ = std::thread([this] { drawerLoop(); });
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait(lock, [this] { return filled_ > 0; });
  taken_ = next_take_;
  next_take_ = (next_take_ + 1) % kBlocks;
  --filled_;
  current_ = blocks_[taken_].data();
  pos_ = 0;
  cv_.notify_all();  // the block read before is free again
}

void NormalStream::drawerLoop() {
  int fill = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mu_);
      // The ring holds the block the loop reads and the filled ones: draw into another.
      cv_.wait(lock, [this] { return done_ || filled_ + (taken_ >= 0 ? 1 : 0) < kBlocks; });
      if (done_) return;
    }
    for (double& v : blocks_[fill]) v = normal_(engine_);
    std::lock_guard<std::mutex> lock(mu_);
    ++filled_;
    fill = (fill + 1) % kBlocks;
    cv_.notify_all();
  }
}

}  // namespace mocaman
