// Injected faults: a scenario's `faults:` list, each {at_s, kind, duration_s, ...}, applied at the
// boundary between the simulated robot and the controller, where a real fault would enter (the F/T
// stream, the button board's messages and pins, odometry, the arm's command channel, the base's
// command delay). docs/reliability.md states what each kind does and the outcome the system
// promises; every fault start and end is an event.
#pragma once
#include <string>
#include <vector>

#include "controller/eigen_types.h"

namespace mocaman {

enum class FaultKind {
  kFtDropout,        // no new F/T samples (the last one repeats, its stamp unchanged)
  kFtNan,            // NaN in every channel
  kFtSaturation,     // one channel at the sensor's range
  kFtBias,           // a bias added: step, or drift at rate_per_s
  kFtNoiseBurst,     // extra Gaussian noise of std `magnitude` (N; a tenth of it on moments)
  kBoardLoss,        // button board messages lost
  kBoardDuplicate,   // every message delivered twice
  kButtonStuck,      // one button held down
  kBoardDisconnect,  // no board messages and no pins read (cable out)
  kOdometryDropout,  // odometry samples stop
  kCommandLoss,      // arm torque commands lost (the robot keeps the last one received)
  kBaseDelaySpike,   // the base command path delayed by extra periods
};

struct FaultSpec {
  FaultKind kind = FaultKind::kFtDropout;
  double at_s = 0.0, duration_s = 0.1;
  double magnitude = 0.0;  // ft_bias: N on every force axis; ft_noise_burst: std [N]
  bool drift = false;      // ft_bias: grows at magnitude per second instead of a step
  int channel = 2;         // ft_saturation: 0..5 (fx fy fz mx my mz)
  int button = 1;          // button_stuck: 1..4
  int extra_periods = 5;   // base_delay_spike
  int line = 0;            // scenario line, for messages
};

const char* faultName(FaultKind kind);
// -1 if unknown.
int faultKindFromName(const std::string& name);
std::string faultKindNames();  // for messages

}  // namespace mocaman
