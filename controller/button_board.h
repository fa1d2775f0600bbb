// ButtonBoard: the handle's Arduino firmware. It samples the 4 pin levels at 200 Hz, debounces
// each (a level must hold for `debounce_samples` consecutive samples), and on each debounced press
// advances that button's state (modulo its number of states) and publishes the 4-element array
// with a new sequence number. Default map = the paper's Table I: button 1 admittance on/off (2
// states), 2 behaviour low/medium/high (3), 3 gripper open/close (2), 4 loco-motion priority (2).
#pragma once
#include <array>

#include "controller/types.h"

namespace mocaman {

struct ButtonBoardConfig {
  double rate_hz = 200.0;
  int debounce_samples = 3;                   // 15 ms at 200 Hz
  std::array<int, 4> states = {2, 3, 2, 2};   // number of states per button
  std::array<int, 4> initial = {0, 1, 0, 0};  // firmware start values
};

class ButtonBoard {
 public:
  explicit ButtonBoard(const ButtonBoardConfig& config);

  // One 200 Hz sample of the pins (true = pressed). Returns true and fills `msg` on a change.
  bool sample(double t, const std::array<bool, 4>& pins, ButtonMsg* msg);
  const std::array<int32_t, 4>& values() const { return values_; }

 private:
  ButtonBoardConfig cfg_;
  std::array<bool, 4> stable_{};
  std::array<int, 4> run_{};
  std::array<int32_t, 4> values_{};
  uint32_t seq_ = 0;
};

}  // namespace mocaman
