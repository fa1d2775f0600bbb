// The with/without cross-correlation of a joint angle (the paper's r*, Table I and Fig. 5):
// each series is time-normalised to 101 samples (linear interpolation over its own time span),
// its mean removed, and the full normalised cross-correlation taken over the lags -100..100:
//   R(k) = sum_n a(n) b(n + k) / sqrt(sum_n a(n)^2 * sum_n b(n)^2).
// r* is the largest R(k), tau_norm = k*/101 the lag where it occurs (positive: b's pattern comes
// later than a's), r0 = R(0). docs/experiment.md gives the definition and its sign convention.
#pragma once
#include <string>
#include <vector>

namespace mocaman {

struct CsvTable;

constexpr int kXcorrSamples = 101;

struct XcorrResult {
  double r_star = 0.0, tau_norm = 0.0, r0 = 0.0;
  std::vector<double> R;  // R(k) for k = -100..100 (201 values)
};

// `t` strictly increasing, same size as `y`, at least 2 samples.
std::vector<double> timeNormalise(const std::vector<double>& t, const std::vector<double>& y, int n = kXcorrSamples);

// Of two series already time-normalised to the same length. Throws std::invalid_argument when
// either has no variation (the correlation is undefined).
XcorrResult crossCorrelate(const std::vector<double>& a, const std::vector<double>& b);

// Column `column` of a trajectory CSV (with a `time_s` column) between from_s and to_s (inclusive).
struct SeriesWindow {
  std::vector<double> t, y;
};
SeriesWindow readSeries(const std::string& csv, const std::string& column, double from_s, double to_s);
// The same from a table already read; `name` (its file) names it in errors.
SeriesWindow seriesOf(const CsvTable& table, const std::string& name, const std::string& column, double from_s,
                      double to_s);

}  // namespace mocaman
