#include "sim/faults/fault_schedule.h"

namespace mocaman {
namespace {
const char* const kNames[] = {"ft_dropout",       "ft_nan",           "ft_saturation",   "ft_bias",
                              "ft_noise_burst",   "board_loss",       "board_duplicate", "button_stuck",
                              "board_disconnect", "odometry_dropout", "command_loss",    "base_delay_spike"};
constexpr int kCount = static_cast<int>(sizeof kNames / sizeof kNames[0]);
}  // namespace

const char* faultName(FaultKind kind) { return kNames[static_cast<int>(kind)]; }

int faultKindFromName(const std::string& name) {
  for (int i = 0; i < kCount; ++i)
    if (name == kNames[i]) return i;
  return -1;
}

std::string faultKindNames() {
  std::string s;
  for (int i = 0; i < kCount; ++i) s += (i ? ", " : "") + std::string(kNames[i]);
  return s;
}

}  // namespace mocaman
