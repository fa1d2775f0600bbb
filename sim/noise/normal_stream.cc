#include "sim/noise/normal_stream.h"

#include <atomic>

namespace mocaman {
namespace {
std::atomic<bool> g_draw_ahead{true};
}  // namespace

void NormalStream::setDrawAhead(bool on) { g_draw_ahead = on; }

NormalStream::NormalStream(uint64_t seed) : engine_(seed), ahead_(g_draw_ahead) {
  for (std::vector<double>& b : blocks_) b.resize(kDraws);
}

NormalStream::~NormalStream() {
  if (!drawer_.joinable()) return;
  ring_.stop();
  drawer_.join();
}

void NormalStream::takeBlock() {
  if (!ahead_) {
    for (double& v : blocks_[0]) v = normal_(engine_);
    current_ = blocks_[0].data();
    pos_ = 0;
    return;
  }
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
