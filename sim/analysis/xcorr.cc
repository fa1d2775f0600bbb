#include "sim/analysis/xcorr.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/io/csv_table.h"

namespace mocaman {

std::vector<double> timeNormalise(const std::vector<double>& t, const std::vector<double>& y, int n) {
  if (t.size() != y.size() || t.size() < 2) throw std::invalid_argument("a series needs at least 2 samples");
  std::vector<double> out(n);
  const double t0 = t.front(), span = t.back() - t.front();
  if (!(span > 0.0)) throw std::invalid_argument("a series spans no time");
  size_t j = 0;
  for (int i = 0; i < n; ++i) {
    const double ti = t0 + span * i / (n - 1);
    while (j + 2 < t.size() && t[j + 1] < ti) ++j;
    const double u = (ti - t[j]) / (t[j + 1] - t[j]);
    out[i] = y[j] + std::clamp(u, 0.0, 1.0) * (y[j + 1] - y[j]);
  }
  return out;
}

XcorrResult crossCorrelate(const std::vector<double>& a_in, const std::vector<double>& b_in) {
  if (a_in.size() != b_in.size() || a_in.empty()) throw std::invalid_argument("series of different lengths");
  const int n = static_cast<int>(a_in.size());
  auto centred = [](std::vector<double> v) {
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    for (double& x : v) x -= mean;
    return v;
  };
  const std::vector<double> a = centred(a_in), b = centred(b_in);
  double aa = 0.0, bb = 0.0;
  for (int i = 0; i < n; ++i) aa += a[i] * a[i], bb += b[i] * b[i];
  // A constant series (up to round-off relative to its own size) has no pattern to correlate.
  double raw_a = 0.0, raw_b = 0.0;
  for (int i = 0; i < n; ++i) raw_a += a_in[i] * a_in[i], raw_b += b_in[i] * b_in[i];
  auto flat = [](double centred_sq, double raw_sq) { return centred_sq == 0.0 || centred_sq <= 1e-24 * raw_sq; };
  if (flat(aa, raw_a) || flat(bb, raw_b))
    throw std::invalid_argument("a series does not vary (its cross-correlation is undefined)");
  const double norm = std::sqrt(aa * bb);
  XcorrResult r;
  r.R.resize(2 * n - 1);
  int best = 0;
  for (int k = -(n - 1); k <= n - 1; ++k) {
    double s = 0.0;
    for (int i = std::max(0, -k); i < std::min(n, n - k); ++i) s += a[i] * b[i + k];
    r.R[k + n - 1] = s / norm;
    if (k == -(n - 1) || r.R[k + n - 1] > r.R[best + n - 1]) best = k;
  }
  r.r_star = r.R[best + n - 1];
  r.tau_norm = static_cast<double>(best) / n;
  r.r0 = r.R[n - 1];
  return r;
}

SeriesWindow readSeries(const std::string& csv, const std::string& column, double from_s, double to_s) {
  return seriesOf(readCsvTable(csv), csv, column, from_s, to_s);
}

SeriesWindow seriesOf(const CsvTable& table, const std::string& csv, const std::string& column, double from_s,
                      double to_s) {
  const int ct = table.column("time_s"), cy = table.column(column);
  if (ct < 0) throw std::runtime_error(csv + ": no column 'time_s'");
  if (cy < 0) throw std::runtime_error(csv + ": no column '" + column + "'");
  SeriesWindow w;
  for (const auto& row : table.rows) {
    if (row[ct] < from_s || row[ct] > to_s) continue;
    if (!std::isfinite(row[cy])) throw std::runtime_error(csv + ": column '" + column + "' is not finite");
    w.t.push_back(row[ct]);
    w.y.push_back(row[cy]);
  }
  if (w.t.size() < 2) throw std::runtime_error(csv + ": fewer than 2 rows of '" + column + "' in the window");
  return w;
}

}  // namespace mocaman
