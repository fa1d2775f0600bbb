#include "sim/analysis/coupled_mode.h"

#include <algorithm>
#include <cmath>

namespace mocaman {

CoupledModeSplit::CoupledModeSplit(double dt, double capacity_s, int decimation, int lags)
    : dt_(dt), decimation_(decimation), lags_(lags) {
  for (int i = 0; i < kChannels; ++i) hp_[i] = Biquad(dt, 0.5, true), lp_[i] = Biquad(dt, 5.0, false);
  capacity_ = static_cast<size_t>(std::max(0.0, capacity_s) / (dt * decimation)) + 2;
  series_.reserve(capacity_);
}

void CoupledModeSplit::add(const Vec3& f, const WorkerInput& u) {
  // The same band-pass on force and input: filters commute with the loop's linear response, so
  // the input's band still predicts the force's band.
  Sample x;
  x << f, u;
  for (int i = 0; i < kChannels; ++i) sum_(i) += lp_[i].step(hp_[i].step(x(i)));
  if (++count_ < decimation_) return;
  if (series_.size() < capacity_) series_.push_back(sum_ / count_);
  sum_.setZero();
  count_ = 0;
}

CoupledModeResult CoupledModeSplit::result() const {
  CoupledModeResult r;
  const int n = static_cast<int>(series_.size());
  constexpr int m = kPlanInputs, s = kSwayInputs;
  const int p = m * lags_ + s * kSwayLags;
  if (n <= lags_) return r;
  // Normal equations of y_k = sum_j B_j u_{k-j} + sum_j C_j w_{k-j} (the plan u over j < lags,
  // the sway w over j < kSwayLags), all three force axes at once.
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(p, p), H = Eigen::MatrixXd::Zero(p, 3);
  Eigen::VectorXd phi(p);
  auto regressors = [&](int k) {
    using Plan = Eigen::Matrix<double, m, 1>;
    for (int j = 0; j < lags_; ++j)
      phi.segment<m>(m * j) = k - j >= 0 ? Plan(series_[k - j].segment<m>(3)) : Plan::Zero();
    for (int j = 0; j < kSwayLags; ++j)
      phi.segment<s>(m * lags_ + s * j) = k - j >= 0 ? Vec3(series_[k - j].tail<s>()) : Vec3::Zero();
  };
  for (int k = 0; k < n; ++k) {
    regressors(k);
    G.selfadjointView<Eigen::Lower>().rankUpdate(phi);
    H += phi * series_[k].head<3>().transpose();
  }
  G = G.selfadjointView<Eigen::Lower>();
  // A still input (a hold) leaves columns of zeros: a ridge far below any real input's energy
  // keeps the system solvable and predicts nothing from them.
  const double ridge = 1e-9 * std::max(1e-12, G.trace() / p) + 1e-12;
  G.diagonal().array() += ridge;
  const Eigen::MatrixXd B = G.ldlt().solve(H);
  // Largest 1 s RMS (an exponential window, as BandForceRms) of each part, after 2 s.
  const double T = dt_ * decimation_, alpha = 1.0 - std::exp(-T / 1.0);
  double ms_c = 0, ms_f = 0, ms_b = 0;
  for (int k = 0; k < n; ++k) {
    regressors(k);
    const Vec3 y = series_[k].head<3>();
    const Vec3 forced = B.transpose() * phi;
    ms_c += alpha * ((y - forced).squaredNorm() - ms_c);
    ms_f += alpha * (forced.squaredNorm() - ms_f);
    ms_b += alpha * (y.squaredNorm() - ms_b);
    if ((k + 1) * T >= 2.0) {
      r.coupled_rms_N = std::max(r.coupled_rms_N, std::sqrt(ms_c));
      r.forced_rms_N = std::max(r.forced_rms_N, std::sqrt(ms_f));
      r.band_rms_N = std::max(r.band_rms_N, std::sqrt(ms_b));
    }
  }
  return r;
}

}  // namespace mocaman
