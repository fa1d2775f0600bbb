#include "controller/button_board.h"

namespace mocaman {

ButtonBoard::ButtonBoard(const ButtonBoardConfig& config) : cfg_(config) {
  for (int i = 0; i < 4; ++i) values_[i] = cfg_.initial[i];
}

bool ButtonBoard::sample(double t, const std::array<bool, 4>& pins, ButtonMsg* msg) {
  bool changed = false;
  for (int i = 0; i < 4; ++i) {
    if (pins[i] == stable_[i]) {
      run_[i] = 0;
      continue;
    }
    if (++run_[i] < cfg_.debounce_samples) continue;
    stable_[i] = pins[i];
    run_[i] = 0;
    if (stable_[i]) {  // debounced press edge
      values_[i] = (values_[i] + 1) % cfg_.states[i];
      changed = true;
    }
  }
  if (changed && msg) {
    msg->data = values_;
    msg->seq = ++seq_;
    msg->stamp_s = t;
  }
  return changed;
}

}  // namespace mocaman
