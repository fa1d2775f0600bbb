// Statistics of a virtual user study (sim/experiment/study.h): the descriptive summary of one
// sample and the paired comparison of two conditions over the same subjects and trials.
// Definitions follow the usual textbook forms and SciPy's defaults, against which the tests
// check them (tests/sim/test_stats.cc):
// - sd: the sample standard deviation (n - 1); median and quartiles by linear interpolation
//   between order statistics (Hyndman and Fan 1996, type 7); IQR = Q3 - Q1.
// - Student's t distribution: its CDF from the regularised incomplete beta function,
//   F(t) = 1 - I_{v/(v+t^2)}(v/2, 1/2) / 2 for t > 0, I_x(a, b) by its continued fraction
//   (modified Lentz; Press et al., Numerical Recipes, 3rd ed., Sec. 6.4); the quantile by
//   bracketing and bisection on that CDF to full double precision.
// - Paired t-test on d = b - a: t = mean(d) / (sd(d) / sqrt(n)), two-sided p with n - 1 degrees
//   of freedom; the 95 % CI of mean(d) = mean(d) -+ t_{0.975, n-1} sd(d) / sqrt(n); effect size
//   dz = mean(d) / sd(d) (Cohen 1988; Lakens 2013).
// - Wilcoxon signed-rank test (two-sided, zero differences dropped, ties given their mid-rank):
//   T = min(W+, W-); exact p from the null distribution of W+ (every sign pattern equally
//   likely) when n <= 50 and there are no ties, otherwise the normal approximation with the tie
//   correction of the variance and no continuity correction.
#pragma once
#include <vector>

namespace mocaman {

struct Summary {
  int n = 0;
  double mean = 0, sd = 0, median = 0, q1 = 0, q3 = 0, iqr = 0, min = 0, max = 0;
};
Summary summarize(const std::vector<double>& x);  // NaN entries are left out

// Linear-interpolation quantile (type 7) of x, p in [0, 1]; x need not be sorted.
double quantile(std::vector<double> x, double p);

double regularizedIncompleteBeta(double a, double b, double x);
double studentTCdf(double t, double dof);
double studentTQuantile(double p, double dof);  // p in (0, 1)

struct PairedTest {
  int n = 0;                          // pairs with both values finite
  double mean_diff = 0, sd_diff = 0;  // of d = b - a
  double ci_low = 0, ci_high = 0;     // 95 % CI of the mean difference
  double t = 0, t_p = 1;              // paired t-test, two-sided
  double dz = 0;                      // mean_diff / sd_diff
  double wilcoxon_T = 0, wilcoxon_p = 1;
  bool wilcoxon_exact = false;
};
// a, b: the two conditions' values, pair i = the same subject and trial. Pairs with a NaN left out.
PairedTest pairedTest(const std::vector<double>& a, const std::vector<double>& b);

struct WilcoxonResult {
  double T = 0, p = 1;
  bool exact = false;
  int n = 0;  // non-zero differences
};
WilcoxonResult wilcoxonSignedRank(const std::vector<double>& d);

}  // namespace mocaman
