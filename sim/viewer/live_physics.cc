#include "sim/viewer/live_physics.h"

namespace mocaman {
namespace {
constexpr double kMaxLag_s = 0.1;                         // behind by more: re-synchronise
constexpr std::chrono::milliseconds kPassBudget{4};       // the most one pass holds the mutex
constexpr std::chrono::microseconds kBetweenPasses{500};  // the window's chance at the mutex
}  // namespace

LivePhysics::~LivePhysics() { stop(); }

void LivePhysics::start(Run& run, std::function<void(Run&)> before_tick) {
  run_ = &run;
  before_tick_ = std::move(before_tick);
  thread_ = std::thread([this] { loop(); });
}

void LivePhysics::stop() {
  quit_ = true;
  if (thread_.joinable()) thread_.join();
}

void LivePhysics::loop() {
  while (!quit_) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pass(Clock::now());
    }
    std::this_thread::sleep_for(kBetweenPasses);
  }
}

bool LivePhysics::tick() {
  if (before_tick_) before_tick_(*run_);
  return run_->advance(1);
}

void LivePhysics::pass(Clock::time_point now) {
  if (ended_) return;
  if (controls_.paused) {
    synced_ = false;
    for (; controls_.step_ticks > 0 && !ended_; --controls_.step_ticks) ended_ = !tick();
    return;
  }
  const double sim = static_cast<double>(run_->ticksDone()) * dt_;
  if (!synced_ || controls_.speed != speed0_) {
    synced_ = true;
    wall0_ = last_ = now;
    sim0_ = sim;
    speed0_ = controls_.speed;
    return;
  }
  const double dwall = std::chrono::duration<double>(now - last_).count();
  stats_.wall_s += dwall;
  stats_.requested_s += dwall * speed0_;
  last_ = now;
  const double target = sim0_ + speed0_ * std::chrono::duration<double>(now - wall0_).count();
  const long ticks0 = run_->ticksDone();
  while (static_cast<double>(run_->ticksDone()) * dt_ < target - 0.5 * dt_ && Clock::now() - now < kPassBudget)
    if (!tick()) {
      ended_ = true;
      break;
    }
  const double done = static_cast<double>(run_->ticksDone()) * dt_;
  stats_.sim_s += static_cast<double>(run_->ticksDone() - ticks0) * dt_;
  if (target - done > kMaxLag_s * speed0_) {  // a loaded machine: give up the lag, do not race
    stats_.dropped_s += target - done;
    synced_ = false;
  }
}

}  // namespace mocaman
