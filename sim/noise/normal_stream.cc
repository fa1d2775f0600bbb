#include "sim/noise/normal_stream.h"

namespace mocaman {

NormalStream::NormalStream(uint64_t seed) : engine_(seed) {
  for (std::vector<double>& b : blocks_) b.resize(kDraws);
}

NormalStream::~NormalStream() {
  if (!drawer_.joinable()) return;
  ring_.stop();
  drawer_.join();
}

void NormalStream::takeBlock() {
  if (!drawer_.joinable()) drawer_ = std::thread([this] { drawerLoop(); });
  current_ = blocks_[ring_.read()].data();  // the drawer never closes the ring: always a block
  pos_ = 0;
}

void NormalStream::drawerLoop() {
  for (;;) {
    const int b = ring_.fill();
    if (b < 0) return;  // the stream is being destroyed
    for (double& v : blocks_[b]) v = normal_(engine_);
    ring_.filled();
  }
}

}  // namespace mocaman
