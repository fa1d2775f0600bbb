// The with/without cross-correlation of a joint angle (the paper's r*, Table I and Fig. 5): the
// full normalised cross-correlation of two series a (n samples) and b (m samples) over every lag
// k = -(n-1)..(m-1), the shorter zero-padded (as MATLAB's xcorr 'coeff'):
//   R(k) = sum_i a(i) b(i + k) / sqrt(sum_i a(i)^2 * sum_j b(j)^2).
// r* is the largest R(k), tau_norm = k* / max(n, m) the lag where it occurs (positive: b's
// pattern comes later than a's), r0 = R(0). Two choices (XcorrOptions): each series' mean removed
// first or not (centred; un-centred, angles of one sign give R in [0, 1]), and each series kept in
// its own time (both sampled at one common step, so different durations stay different) or
// time-normalised to 101 samples over its own span. docs/experiment.md gives the definitions,
// which reading the paper's wording supports (the default) and the sign convention.
#pragma once
#include <string>
#include <vector>

namespace mocaman {

struct CsvTable;

constexpr int kXcorrSamples = 101;

struct XcorrOptions {
  bool centred = false;   // remove each series' mean first
  bool resample = false;  // time-normalise each to kXcorrSamples (else: its own time)
};

struct XcorrResult {
  double r_star = 0.0, tau_norm = 0.0, r0 = 0.0;
  std::vector<double> R;    // R(k) for k = -(n-1)..(m-1) (201 values for two 101-sample series)
  std::vector<double> tau;  // k / max(n, m), for each R
};

// `t` strictly increasing, same size as `y`, at least 2 samples.
std::vector<double> timeNormalise(const std::vector<double>& t, const std::vector<double>& y, int n = kXcorrSamples);
// The same interpolation at t0 + step i (step > 0) instead of over the span (step 0).
std::vector<double> timeNormalise(const std::vector<double>& t, const std::vector<double>& y, int n, double step);

// Of two uniformly sampled series (any lengths). Throws std::invalid_argument when either has no
// variation (centred) or is all zero (un-centred): the correlation is undefined.
XcorrResult crossCorrelate(const std::vector<double>& a, const std::vector<double>& b, bool centred = true);
// `t` strictly increasing: y resampled at t0, t0 + step, ... up to its last time.
std::vector<double> uniformSamples(const std::vector<double>& t, const std::vector<double>& y, double step);

// Column `column` of a trajectory CSV (with a `time_s` column) between from_s and to_s (inclusive).
struct SeriesWindow {
  std::vector<double> t, y;
};
SeriesWindow readSeries(const std::string& csv, const std::string& column, double from_s, double to_s);
// The same from a table already read; `name` (its file) names it in errors.
SeriesWindow seriesOf(const CsvTable& table, const std::string& name, const std::string& column, double from_s,
                      double to_s);

// Two windows as the options say: time-normalised, or both at the finer of their mean sample steps.
XcorrResult crossCorrelate(const SeriesWindow& a, const SeriesWindow& b, const XcorrOptions& options);
// R on the normalised lags -1..1 in `points` steps (linear in tau, 0 beyond the curve's lags): the
// curves of different joints and lengths side by side for the figure.
std::vector<double> curveOnCommonLags(const XcorrResult& r, int points = 2 * kXcorrSamples - 1);

}  // namespace mocaman
