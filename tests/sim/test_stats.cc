// The study statistics (sim/analysis/stats.h) against SciPy/NumPy, computed independently at test
// time by tests/support/stats_reference.py on four data sets (no ties: exact Wilcoxon; zeros and
// ties: normal approximation with tie correction; n = 18; n = 60 > 50) and on the t
// distribution's CDF and quantile and the incomplete beta function over a grid. Every value
// must agree to 1e-9 (relative where the value exceeds 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/analysis/stats.h"
#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

using Line = std::vector<std::string>;

std::vector<Line> referenceLines() {
  const std::string cmd = "/usr/bin/python3 " + test::src("tests/support/stats_reference.py");
  FILE* p = popen(cmd.c_str(), "r");
  std::vector<Line> out;
  if (!p) return out;
  std::string text;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  EXPECT_EQ(pclose(p), 0) << "stats_reference.py failed (python3-scipy: scripts/setup.sh)";
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    Line l;
    for (std::string w; ls >> w;) l.push_back(w);
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

std::vector<double> numbers(const Line& l, size_t from = 1) {
  std::vector<double> v;
  for (size_t i = from; i < l.size(); ++i) v.push_back(std::stod(l[i]));
  return v;
}

void expectClose(double got, double want, const std::string& what) {
  EXPECT_NEAR(got, want, 1e-9 * std::max(1.0, std::abs(want))) << what;
}

struct DataSet {
  std::vector<double> a, b;
  std::map<std::string, double> ref;
};

std::map<std::string, DataSet> dataSets(const std::vector<Line>& lines, std::vector<Line>* functions) {
  std::map<std::string, DataSet> sets;
  std::string current;
  for (const Line& l : lines) {
    if (l[0] == "set") {
      current = l.at(1);
    } else if (current == "functions") {
      functions->push_back(l);
    } else if (l[0] == "a" || l[0] == "b") {
      (l[0] == "a" ? sets[current].a : sets[current].b) = numbers(l);
    } else {
      sets[current].ref[l[0]] = std::stod(l.at(1));
    }
  }
  return sets;
}

TEST(Stats, SummaryAndPairedTestsAgreeWithScipyOnFourDataSets) {
  std::vector<Line> functions;
  const auto sets = dataSets(referenceLines(), &functions);
  ASSERT_EQ(sets.size(), 4u);
  for (const auto& [name, s] : sets) {
    SCOPED_TRACE(name);
    const Summary sum = summarize(s.b);
    expectClose(sum.mean, s.ref.at("mean"), "mean");
    expectClose(sum.sd, s.ref.at("sd"), "sd");
    expectClose(sum.median, s.ref.at("median"), "median");
    expectClose(sum.iqr, s.ref.at("iqr"), "iqr");
    const PairedTest t = pairedTest(s.a, s.b);
    expectClose(t.t, s.ref.at("t"), "t");
    expectClose(t.t_p, s.ref.at("t_p"), "t_p");
    expectClose(t.ci_low, s.ref.at("ci_low"), "ci_low");
    expectClose(t.ci_high, s.ref.at("ci_high"), "ci_high");
    expectClose(t.dz, s.ref.at("dz"), "dz");
    expectClose(t.wilcoxon_T, s.ref.at("wilcoxon_T"), "wilcoxon_T");
    expectClose(t.wilcoxon_p, s.ref.at("wilcoxon_p"), "wilcoxon_p");
  }
  EXPECT_TRUE(pairedTest(sets.at("six").a, sets.at("six").b).wilcoxon_exact);
  EXPECT_FALSE(pairedTest(sets.at("ties_zero").a, sets.at("ties_zero").b).wilcoxon_exact);
  EXPECT_FALSE(pairedTest(sets.at("sixty").a, sets.at("sixty").b).wilcoxon_exact);
}

TEST(Stats, TDistributionAndIncompleteBetaAgreeWithScipy) {
  std::vector<Line> functions;
  dataSets(referenceLines(), &functions);
  int n = 0;
  for (const Line& l : functions) {
    const std::vector<double> v = numbers(l);
    const std::string what = l[0] + " " + l[1] + " " + l[2];
    if (l[0] == "tcdf") expectClose(studentTCdf(v[0], v[1]), v[2], what), ++n;
    if (l[0] == "tq") expectClose(studentTQuantile(v[0], v[1]), v[2], what), ++n;
    if (l[0] == "betainc") expectClose(regularizedIncompleteBeta(v[0], v[1], v[2]), v[3], what), ++n;
  }
  EXPECT_EQ(n, 25 + 20 + 5);
}

// Textbook values: t_{0.975} with 1 and 5 degrees of freedom (any t table: 12.706, 2.571), and
// the exact signed-rank p of n = 5 all positive (2 / 2^5).
TEST(Stats, TextbookValues) {
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.706204736174707, 1e-9);
  EXPECT_NEAR(studentTQuantile(0.975, 5), 2.5705818366147395, 1e-9);
  EXPECT_DOUBLE_EQ(wilcoxonSignedRank({1, 2, 3, 4, 5}).p, 2.0 / 32.0);
  EXPECT_EQ(summarize({}).n, 0);
  EXPECT_TRUE(std::isnan(summarize({1.0}).sd));
}

}  // namespace
}  // namespace mocaman
