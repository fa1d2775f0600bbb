// Sweep expansion: grids cross every value of every parameter; random sampling is reproducible
// from its seed and stays in its (log) ranges.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "sim/sweep/sweep.h"
#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

std::string writeSweep(const std::string& name, const std::string& body) {
  const std::string p = ::testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(p) << "name: " << name << "\nscenario: " << MOCAMAN_SOURCE_DIR << "/scenarios/push.yaml\n"
                   << body << "metrics: [human.max_force_N]\n";
  return p;
}

TEST(SweepSpec, GridCrossesAllValuesInOrder) {
  const SweepSpec s = loadSweep(writeSweep("grid",
                                           "parameters:\n  - {path: a.b, values: [1, 2]}\n  - {path: c, linspace: [0, "
                                           "1, 3]}\n  - {path: d, logspace: [1, 100, 3]}\n"));
  const auto runs = expandSweep(s);
  ASSERT_EQ(runs.size(), 18u);  // 2 x 3 x 3, the first parameter varying slowest
  EXPECT_EQ(runs[0].values, (std::vector<std::string>{"1", "0", "1"}));
  EXPECT_EQ(runs[17].values, (std::vector<std::string>{"2", "1", "100"}));
  EXPECT_EQ(runs[4].values, (std::vector<std::string>{"1", "0.5", "10"}));
  EXPECT_EQ(runs[13].values[2], "10");  // the log midpoint
  EXPECT_EQ(runs[5].set.back(), "d=100");
  EXPECT_EQ(runs[7].id, 7);
}

TEST(SweepSpec, RandomSamplesAreSeededAndInRange) {
  const std::string body =
      "random: {samples: 50, seed: 4}\nparameters:\n  - {path: x, range: [10, 20]}\n  - {path: y, range: [0.01, 100], "
      "log: true}\n";
  const auto a = expandSweep(loadSweep(writeSweep("rand_a", body)));
  const auto b = expandSweep(loadSweep(writeSweep("rand_b", body)));
  ASSERT_EQ(a.size(), 50u);
  std::set<std::string> distinct;
  int below_one = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].values, b[i].values);
    const double x = std::stod(a[i].values[0]), y = std::stod(a[i].values[1]);
    EXPECT_GE(x, 10.0);
    EXPECT_LE(x, 20.0);
    EXPECT_GE(y, 0.01);
    EXPECT_LE(y, 100.0);
    below_one += y < 1.0;
    distinct.insert(a[i].values[0]);
  }
  EXPECT_EQ(distinct.size(), 50u);
  EXPECT_GT(below_one, 10);  // log sampling: half the decades lie below 1
  EXPECT_LT(below_one, 40);
  const auto c = expandSweep(loadSweep(writeSweep("rand_c",
                                                  "random: {samples: 50, seed: 5}\nparameters:\n  - {path: x, range: "
                                                  "[10, 20]}\n  - {path: y, range: [0.01, 100], log: true}\n")));
  EXPECT_NE(a[0].values, c[0].values);
}

}  // namespace
}  // namespace mocaman
