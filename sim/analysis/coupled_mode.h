// The stability verdict that separates causes: the hand force's 0.5-5 Hz band (the band of
// band_power.h) split into the part the worker's own input explains (the forced response: its
// planned hand motion, the forces it imposes and the sway its gait gives its shoulder, passed
// through the closed loop) and the rest (energy the loop itself sustains: a coupled mode). The
// forced part is the best causal linear prediction of the force from the input over the last
// second (the sway's over two samples, below: a least-squares FIR, the time-domain form of the
// coherent output power, Bendat and Piersol); what no such filter of the input can produce (an oscillation that
// persists while the input is still, or one at a frequency the input does not carry) is the coupled part. Each is
// reported as its largest 1 s RMS after the first 2 s, as stability.band_force_rms_N is (docs/stability.md).
#pragma once
#include <vector>

#include "controller/band_power.h"
#include "controller/eigen_types.h"

namespace mocaman {

// The worker's own movement, all in world: its intended hand position (3), any force it imposes
// outright, as a scripted push does (3), and its gait's sway of the shoulder the arm hangs from
// (3: the arm holds the hand on its plan, but the moving anchor shakes the hand through the
// arm's compliance and mass). Only what the worker does of itself: the trunk's following of the
// robot's heading is the loop's, not an input.
constexpr int kPlanInputs = 6, kSwayInputs = 3, kWorkerInputs = kPlanInputs + kSwayInputs;
using WorkerInput = Eigen::Matrix<double, kWorkerInputs, 1>;
// The sway's filter is two taps long, not a second: the sway is one sinusoid per axis (sideways
// at the stride's frequency, up at twice it), and a linear loop's response to a sinusoid is its
// gain and phase there, which two taps give. A second-long filter of it has freedom enough to
// fit a coupled mode by chance: on the 1500 N/m walker it "explained" the mode as well with
// another run's sway, or its own shifted by 1.5 s, as with the true one (docs/stability.md).
constexpr int kSwayLags = 2;

struct CoupledModeResult {
  double coupled_rms_N = 0.0;  // largest 1 s RMS of the band force no filter of the input explains
  double forced_rms_N = 0.0;   // largest 1 s RMS of the part it explains
  double band_rms_N = 0.0;     // largest 1 s RMS of the whole band (decimated: ~ band_force_rms_N)
};

class CoupledModeSplit {
 public:
  // dt: the tick; the band-passed signals are averaged over `decimation` ticks (25 Hz at 1 kHz),
  // and the FIR of the planned inputs spans `lags` samples of them (1 s). `capacity_s` reserves
  // the series up front (the 1 kHz path allocates nothing); beyond it the split stops recording.
  CoupledModeSplit(double dt, double capacity_s, int decimation = 40, int lags = 25);
  // Every tick: the hand's force on the handle and the worker's input.
  void add(const Vec3& force_N, const WorkerInput& input);
  CoupledModeResult result() const;

 private:
  double dt_;
  int decimation_, lags_, count_ = 0;
  static constexpr int kChannels = 3 + kWorkerInputs;  // force (3), input
  using Sample = Eigen::Matrix<double, kChannels, 1>;
  Biquad hp_[kChannels], lp_[kChannels];
  Sample sum_ = Sample::Zero();
  std::vector<Sample> series_;  // decimated
  size_t capacity_;
};

}  // namespace mocaman
