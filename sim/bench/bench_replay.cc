#include "sim/bench/bench_replay.h"

#include <algorithm>
#include <chrono>

namespace mocaman {

void StepRecorder::start(const mjModel* m, const mjData* d) {
  nq_ = m->nq, nv_ = m->nv, na_ = m->na, nu_ = m->nu, nbody_ = m->nbody, neq_ = m->neq;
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
  eq_.insert(eq_.end(), snap.model->eq_active, snap.model->eq_active + neq_);
  push(d);
}

size_t StepRecorder::steps() const {
  const size_t per = static_cast<size_t>(nu_ + 6 * nbody_ + nv_);
  return per ? inputs_.size() / per : 0;
}

double StepRecorder::replay(mjModel* m, mjData* d) const { return replay(m, d, 0, steps()); }

double StepRecorder::replay(mjModel* m, mjData* d, size_t first, size_t last) const {
  last = std::min(last, steps());
  if (first >= last) return 0.0;
  const size_t ns = static_cast<size_t>(nq_ + 2 * nv_ + na_ + 1);
  const size_t ni = static_cast<size_t>(nu_ + 6 * nbody_ + nv_);
  const auto t0 = std::chrono::steady_clock::now();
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
    std::copy(eq_.begin() + static_cast<long>(k) * neq_, eq_.begin() + static_cast<long>(k + 1) * neq_, m->eq_active);
    mj_step(m, d);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
         static_cast<double>(last - first);
}

}  // namespace mocaman
