#include "sim/analysis/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace mocaman {
namespace {

std::vector<double> finite(const std::vector<double>& x) {
  std::vector<double> out;
  for (double v : x)
    if (!std::isnan(v)) out.push_back(v);
  return out;
}

// The continued fraction of I_x(a, b) (Numerical Recipes 3rd ed., Sec. 6.4, betacf), modified
// Lentz's method; converges fast for x < (a + 1) / (a + b + 2).
double betaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-16;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 - qab * x / qap;
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    d = std::abs(d) < kTiny ? kTiny : d;
    c = 1.0 + aa / c;
    c = std::abs(c) < kTiny ? kTiny : c;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    d = std::abs(d) < kTiny ? kTiny : d;
    c = 1.0 + aa / c;
    c = std::abs(c) < kTiny ? kTiny : c;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < kEps) return h;
  }
  throw std::runtime_error("incomplete beta: no convergence");
}

double normalSf(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

// Mid-ranks (1-based) of x; `ties` gets the size of every group of equal values (> 1).
std::vector<double> midRanks(const std::vector<double>& x, std::vector<int>* ties) {
  std::vector<size_t> idx(x.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](size_t i, size_t j) { return x[i] < x[j]; });
  std::vector<double> r(x.size());
  for (size_t i = 0; i < idx.size();) {
    size_t j = i;
    while (j + 1 < idx.size() && x[idx[j + 1]] == x[idx[i]]) ++j;
    for (size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
    if (j > i) ties->push_back(static_cast<int>(j - i + 1));
    i = j + 1;
  }
  return r;
}

// P(W+ <= w) under the null: the number of subsets of {1..n} with sum <= w over 2^n.
double signedRankCdf(int n, int w) {
  const int max_sum = n * (n + 1) / 2;
  std::vector<double> count(static_cast<size_t>(max_sum + 1), 0.0);
  count[0] = 1.0;
  for (int k = 1; k <= n; ++k)
    for (int s = max_sum; s >= k; --s) count[static_cast<size_t>(s)] += count[static_cast<size_t>(s - k)];
  double below = 0.0;
  for (int s = 0; s <= std::min(w, max_sum); ++s) below += count[static_cast<size_t>(s)];
  return below / std::ldexp(1.0, n);
}

}  // namespace

double quantile(std::vector<double> x, double p) {
  x = finite(x);
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(x.begin(), x.end());
  const double h = p * static_cast<double>(x.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

Summary summarize(const std::vector<double>& raw) {
  const std::vector<double> x = finite(raw);
  Summary s;
  s.n = static_cast<int>(x.size());
  if (x.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.mean = s.sd = s.median = s.q1 = s.q3 = s.iqr = s.min = s.max = nan;
    return s;
  }
  s.mean = std::accumulate(x.begin(), x.end(), 0.0) / s.n;
  double ss = 0.0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : std::numeric_limits<double>::quiet_NaN();
  s.median = quantile(x, 0.5);
  s.q1 = quantile(x, 0.25);
  s.q3 = quantile(x, 0.75);
  s.iqr = s.q3 - s.q1;
  s.min = *std::min_element(x.begin(), x.end());
  s.max = *std::max_element(x.begin(), x.end());
  return s;
}

double regularizedIncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double ln_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(ln_front);
  // The fraction converges for x below (a + 1) / (a + b + 2); above, by the symmetry I_x(a, b) = 1 - I_{1-x}(b, a).
  if (x < (a + 1.0) / (a + b + 2.0)) return front * betaContinuedFraction(a, b, x) / a;
  return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;
}

double studentTCdf(double t, double dof) {
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double tail = 0.5 * regularizedIncompleteBeta(0.5 * dof, 0.5, dof / (dof + t * t));  // P(T > |t|)
  return t > 0 ? 1.0 - tail : tail;
}

double studentTQuantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("t quantile: p must be in (0, 1)");
  if (p == 0.5) return 0.0;
  // Bracket, then bisect to the last representable step: the CDF is monotone.
  double lo = -1.0, hi = 1.0;
  while (studentTCdf(lo, dof) > p) lo *= 2.0;
  while (studentTCdf(hi, dof) < p) hi *= 2.0;
  for (int i = 0; i < 2000; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (studentTCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

WilcoxonResult wilcoxonSignedRank(const std::vector<double>& raw) {
  const std::vector<double> d_all = finite(raw);
  std::vector<double> d, mag;
  for (double v : d_all)
    if (v != 0.0) d.push_back(v), mag.push_back(std::abs(v));
  WilcoxonResult w;
  w.n = static_cast<int>(d.size());
  if (w.n == 0) return w;  // p = 1: no evidence of a difference
  std::vector<int> ties;
  const std::vector<double> r = midRanks(mag, &ties);
  double plus = 0.0, minus = 0.0;
  for (size_t i = 0; i < d.size(); ++i) (d[i] > 0 ? plus : minus) += r[i];
  w.T = std::min(plus, minus);
  const bool zeros = d.size() != d_all.size();
  w.exact = d_all.size() <= 50 && !zeros && ties.empty();
  const double n = w.n;
  if (w.exact) {
    const int center = w.n * (w.n + 1) / 2 / 2;  // of W+'s range 0..n(n+1)/2 (floored, as SciPy)
    const int wp = static_cast<int>(plus);
    if (wp == center) {
      w.p = 1.0;
    } else {
      const double p_less = signedRankCdf(w.n, wp);
      const double p_greater = 1.0 - signedRankCdf(w.n, wp - 1);
      w.p = std::min(1.0, 2.0 * std::min(p_less, p_greater));
    }
    return w;
  }
  double var = n * (n + 1.0) * (2.0 * n + 1.0);
  for (int t : ties) var -= 0.5 * t * (static_cast<double>(t) * t - 1.0);
  const double z = (w.T - 0.25 * n * (n + 1.0)) / std::sqrt(var / 24.0);
  w.p = std::min(1.0, 2.0 * normalSf(std::abs(z)));
  return w;
}

PairedTest pairedTest(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("paired test: the conditions differ in length");
  std::vector<double> d;
  for (size_t i = 0; i < a.size(); ++i)
    if (!std::isnan(a[i]) && !std::isnan(b[i])) d.push_back(b[i] - a[i]);
  PairedTest t;
  t.n = static_cast<int>(d.size());
  const Summary s = summarize(d);
  t.mean_diff = s.mean;
  t.sd_diff = s.sd;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (t.n < 2) {
    t.ci_low = t.ci_high = t.t = t.t_p = t.dz = nan;
  } else {
    const double se = s.sd / std::sqrt(static_cast<double>(t.n));
    const double q = studentTQuantile(0.975, t.n - 1);
    t.ci_low = s.mean - q * se, t.ci_high = s.mean + q * se;
    t.t = s.sd > 0 ? s.mean / se : (s.mean == 0 ? 0.0 : std::copysign(INFINITY, s.mean));
    t.t_p = s.sd > 0 ? regularizedIncompleteBeta(0.5 * (t.n - 1), 0.5, (t.n - 1) / (t.n - 1 + t.t * t.t))
                     : (s.mean == 0 ? 1.0 : 0.0);
    t.dz = s.sd > 0 ? s.mean / s.sd : nan;
  }
  const WilcoxonResult w = wilcoxonSignedRank(d);
  t.wilcoxon_T = w.T, t.wilcoxon_p = w.p, t.wilcoxon_exact = w.exact;
  return t;
}

}  // namespace mocaman
