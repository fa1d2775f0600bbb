// The state and inputs of every step of a closed-loop run, to replay bare mj_step on exactly that
// trajectory: the physics' own cost on the same model, states and contacts. Writing a recorded
// step into mjData costs about 0.2 us (2 kB of copies), ~1 % of a step: it is kept out of the
// timing, which bounds each mj_step alone and takes the clock's own cost off.
#pragma once
#include <mujoco/mujoco.h>

#include <vector>

#include "sim/runner/step_snapshot.h"

namespace mocaman {

class StepRecorder : public RunObserver {
 public:
  void start(const mjModel* m, const mjData* d);
  void onStep(const StepSnapshot& snap) override;
  size_t steps() const;
  // Seconds per mj_step of replaying every recorded step on (m, d); or steps [first, last) only.
  double replay(mjModel* m, mjData* d) const;
  double replay(mjModel* m, mjData* d, size_t first, size_t last) const;
  // What a steady_clock reading adds to an interval it bounds [s]: the median of back-to-back pairs.
  static double clockOverhead_s();

 private:
  void push(const mjData* d);
  int nq_ = 0, nv_ = 0, na_ = 0, nu_ = 0, nbody_ = 0, neq_ = 0, nmocap_ = 0;
  std::vector<double> state_;   // qpos, qvel, act, qacc_warmstart, time before each step
  std::vector<double> inputs_;  // ctrl, xfrc_applied, qfrc_applied, mocap_pos, mocap_quat of each step
  std::vector<mjtByte> eq_;     // eq_active of each step
};

}  // namespace mocaman
