// LivePhysics: the run's loop on a thread of its own, paced against the wall clock, while the
// window's thread draws (as MuJoCo's `simulate` splits them). Each pass it takes the mutex, runs
// the ticks that bring simulated time up to the wall clock times the speed (at most a few ms of
// work, so that the window gets the mutex between passes), and lets go. Fallen behind by more
// than 0.1 s of simulated time (a loaded machine), it re-synchronises instead of racing to catch
// up, and counts the time given up. The window reads the world and the last step's snapshot under
// the same mutex: the physics is still then, as in a copy.
#pragma once
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <thread>

#include "sim/runner/run.h"

namespace mocaman {

struct PhysicsControls {
  double speed = 1.0;  // simulated seconds per wall second
  bool paused = false;
  long step_ticks = 0;  // ticks to run while paused (single steps)
};

struct PacingStats {
  double sim_s = 0.0;        // simulated while running
  double wall_s = 0.0;       // wall time while running
  double dropped_s = 0.0;    // simulated time given up at re-synchronisations
  double requested_s = 0.0;  // what the wall clock times the speed asked for
};

class LivePhysics : public RunObserver {
 public:
  explicit LivePhysics(double dt_s) : dt_(dt_s) {}
  ~LivePhysics() override;
  // run.start() done; the run observed by this (RunOptions::observer). `before_tick` (if any)
  // runs before every tick, under the mutex: the person's hand set for it.
  void start(Run& run, std::function<void(Run&)> before_tick = {});
  void stop();  // joins the thread

  std::mutex& mutex() { return mutex_; }
  // Under the mutex:
  PhysicsControls& controls() { return controls_; }
  const StepSnapshot& snapshot() const { return snap_; }
  bool ended() const { return ended_; }
  const PacingStats& stats() const { return stats_; }

  void onStep(const StepSnapshot& s) override { snap_ = s; }

 private:
  using Clock = std::chrono::steady_clock;
  void loop();
  void pass(Clock::time_point now);
  bool tick();  // false once the run has ended

  Run* run_ = nullptr;
  std::function<void(Run&)> before_tick_;
  double dt_;
  std::mutex mutex_;
  std::thread thread_;
  std::atomic<bool> quit_{false};
  PhysicsControls controls_;
  StepSnapshot snap_;
  bool ended_ = false;
  PacingStats stats_;
  // The synchronisation point: simulated time sim0_ at wall time wall0_, at speed speed0_.
  bool synced_ = false;
  Clock::time_point wall0_, last_;
  double sim0_ = 0.0, speed0_ = 1.0;
};

}  // namespace mocaman
