#include "sim/bench/bench_replay.h"

#include <algorithm>
#include <chrono>
#include <vector>

namespace mocaman {

using Clock = std::chrono::steady_clock;

void StepRecorder::start(const mjModel* m, const mjData* d) {
  nq_ = m->nq, nv_ = m->nv, na_ = m->na, nu_ = m->nu, nbody_ = m->nbody, neq_ = m->neq, nmocap_ = m->nmocap;
  state_.clear(), inputs_.clear(), eq_.clear();
  push(d);
}

void StepRecorder::push(const mjData* d) {
  state_.insert(state_.end(), d->qpos, d->qpos + nq_);
  state_.insert(state_.end(), d->qvel, d->qvel + nv_);
  state_.insert(state_.end(), d->act, d->act + na_);
  state_.insert(state_.end(), d->qacc_warmstart, d->qacc_warmstart + nv_);
  state_.push_back(d->time);
}

void StepRecorder::onStep(const StepSnapshot& snap) {
  const mjData* d = snap.data;
  inputs_.insert(inputs_.end(), d->ctrl, d->ctrl + nu_);
  inputs_.insert(inputs_.end(), d->xfrc_applied, d->xfrc_applied + 6 * nbody_);
  inputs_.insert(inputs_.end(), d->qfrc_applied, d->qfrc_applied + nv_);
  inputs_.insert(inputs_.end(), d->mocap_pos, d->mocap_pos + 3 * nmocap_);  // the worker's trunk
  inputs_.insert(inputs_.end(), d->mocap_quat, d->mocap_quat + 4 * nmocap_);
  eq_.insert(eq_.end(), snap.model->eq_active, snap.model->eq_active + neq_);
  push(d);
}

size_t StepRecorder::steps() const {
  const size_t per = static_cast<size_t>(nu_ + 6 * nbody_ + nv_ + 7 * nmocap_);
  return per ? inputs_.size() / per : 0;
}

double StepRecorder::replay(mjModel* m, mjData* d) const { return replay(m, d, 0, steps()); }

double StepRecorder::replay(mjModel* m, mjData* d, size_t first, size_t last) const {
  last = std::min(last, steps());
  if (first >= last) return 0.0;
  const size_t ns = static_cast<size_t>(nq_ + 2 * nv_ + na_ + 1);
  const size_t ni = static_cast<size_t>(nu_ + 6 * nbody_ + nv_ + 7 * nmocap_);
  Clock::duration stepping{};
  for (size_t k = first; k < last; ++k) {
    const double* s = state_.data() + k * ns;
    mju_copy(d->qpos, s, nq_);
    mju_copy(d->qvel, s + nq_, nv_);
    mju_copy(d->act, s + nq_ + nv_, na_);
    mju_copy(d->qacc_warmstart, s + nq_ + nv_ + na_, nv_);
    d->time = s[ns - 1];
    const double* in = inputs_.data() + k * ni;
    mju_copy(d->ctrl, in, nu_);
    mju_copy(d->xfrc_applied, in + nu_, 6 * nbody_);
    mju_copy(d->qfrc_applied, in + nu_ + 6 * nbody_, nv_);
    mju_copy(d->mocap_pos, in + nu_ + 6 * nbody_ + nv_, 3 * nmocap_);
    mju_copy(d->mocap_quat, in + nu_ + 6 * nbody_ + nv_ + 3 * nmocap_, 4 * nmocap_);
    std::copy(eq_.begin() + static_cast<long>(k) * neq_, eq_.begin() + static_cast<long>(k + 1) * neq_, m->eq_active);
    const Clock::time_point t0 = Clock::now();
    mj_step(m, d);
    stepping += Clock::now() - t0;
  }
  const double n = static_cast<double>(last - first);
  return std::chrono::duration<double>(stepping).count() / n - clockOverhead_s();
}

double StepRecorder::clockOverhead_s() {
  static const double overhead = [] {
    std::vector<Clock::duration> pairs(2001);
    for (Clock::duration& p : pairs) {
      const Clock::time_point a = Clock::now();
      p = Clock::now() - a;
    }
    std::nth_element(pairs.begin(), pairs.begin() + 1000, pairs.end());
    return std::chrono::duration<double>(pairs[1000]).count();
  }();
  return overhead;
}

}  // namespace mocaman
