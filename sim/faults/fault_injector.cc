#include "sim/faults/fault_injector.h"

#include <cmath>
#include <limits>

#include "sim/world/world.h"

namespace mocaman {

FaultInjector::FaultInjector(std::vector<FaultSpec> faults, uint64_t seed, const Vec6& sensor_range)
    : faults_(std::move(faults)), on_(faults_.size(), 0), rng_(seed ^ 0x9e3779b97f4a7c15ull), range_(sensor_range) {}

bool FaultInjector::active(FaultKind kind) const {
  for (size_t i = 0; i < faults_.size(); ++i)
    if (on_[i] && faults_[i].kind == kind) return true;
  return false;
}

void FaultInjector::beginTick(double t, World& world, std::vector<FaultTransition>& out) {
  int extra_delay = 0;
  for (size_t i = 0; i < faults_.size(); ++i) {
    const FaultSpec& f = faults_[i];
    const bool on = t + 1e-12 >= f.at_s && t + 1e-12 < f.at_s + f.duration_s;
    if (on != (on_[i] != 0)) out.push_back({&f, on});
    on_[i] = on;
    if (on && f.kind == FaultKind::kBaseDelaySpike) extra_delay = std::max(extra_delay, f.extra_periods);
  }
  world.setOdometryFrozen(active(FaultKind::kOdometryDropout));
  world.setExtraBaseDelay(extra_delay);
}

void FaultInjector::pins(std::array<bool, 4>& pins) const {
  for (size_t i = 0; i < faults_.size(); ++i) {
    if (!on_[i]) continue;
    if (faults_[i].kind == FaultKind::kButtonStuck) pins[static_cast<size_t>(faults_[i].button - 1)] = true;
    if (faults_[i].kind == FaultKind::kBoardDisconnect) pins.fill(false);
  }
}

void FaultInjector::boardMessage(bool& have, bool& duplicate_pending) const {
  if (have && (active(FaultKind::kBoardLoss) || active(FaultKind::kBoardDisconnect))) {
    have = false;
    return;
  }
  if (have) {
    duplicate_pending = active(FaultKind::kBoardDuplicate);
  } else if (duplicate_pending) {  // the same message (same sequence number) once more
    have = true;
    duplicate_pending = false;
  }
}

void FaultInjector::ftSample(double t, FtSample& s) {
  for (size_t i = 0; i < faults_.size(); ++i) {
    if (!on_[i]) continue;
    const FaultSpec& f = faults_[i];
    switch (f.kind) {
      case FaultKind::kFtDropout:
        if (have_last_ft_) s = last_ft_;
        break;
      case FaultKind::kFtNan: s.wrench.setConstant(std::numeric_limits<double>::quiet_NaN()); break;
      case FaultKind::kFtSaturation: s.wrench(f.channel) = range_(f.channel); break;
      case FaultKind::kFtBias: s.wrench.head<3>().array() += f.drift ? f.magnitude * (t - f.at_s) : f.magnitude; break;
      case FaultKind::kFtNoiseBurst:
        for (int k = 0; k < 6; ++k) s.wrench(k) += (k < 3 ? 1.0 : 0.1) * f.magnitude * normal_(rng_);
        break;
      default: break;
    }
  }
  last_ft_ = s;
  have_last_ft_ = true;
}

int FaultInjector::command(Command& cmd) {
  if (active(FaultKind::kCommandLoss) && have_last_cmd_) {
    cmd.tau_Nm = last_cmd_.tau_Nm;  // the arm's packet is lost; the base and gripper have their own links
    return ++lost_;
  }
  last_cmd_ = cmd;
  have_last_cmd_ = true;
  lost_ = 0;
  return 0;
}

}  // namespace mocaman
