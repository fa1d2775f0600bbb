// FaultInjector: applies the scenario's fault schedule each tick, in the order the data flows:
// the worker's pins, the board's message, the F/T sample, the arm command. Odometry dropout and
// base delay spikes are switched on the World (its drivers). It reports starts and ends.
#pragma once
#include <array>
#include <random>
#include <vector>

#include "controller/types.h"
#include "sim/faults/fault_schedule.h"

namespace mocaman {

class World;

struct FaultTransition {
  const FaultSpec* fault;
  bool started;  // else ended
};

class FaultInjector {
 public:
  FaultInjector(std::vector<FaultSpec> faults, uint64_t seed, const Vec6& sensor_range);

  // Start of tick t: which faults begin or end now (appended to `out`); switches World faults.
  void beginTick(double t, World& world, std::vector<FaultTransition>& out);
  void pins(std::array<bool, 4>& pins) const;
  // `have` says whether a message was produced this tick; the injector may drop it, or deliver
  // the last one (the caller's message buffer still holds it) once more on the next tick.
  void boardMessage(bool& have, bool& duplicate_pending) const;
  void ftSample(double t, FtSample& sample);
  // The driver: a lost command is replaced by the last one received. Returns consecutive losses.
  int command(Command& cmd);

  bool active(FaultKind kind) const;
  size_t count() const { return faults_.size(); }

 private:
  std::vector<FaultSpec> faults_;
  std::vector<char> on_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vec6 range_;
  FtSample last_ft_;
  bool have_last_ft_ = false;
  Command last_cmd_;
  bool have_last_cmd_ = false;
  int lost_ = 0;
  // (the injector's rng is its own: a fault never shifts the sensor noise of the world)
};

}  // namespace mocaman
