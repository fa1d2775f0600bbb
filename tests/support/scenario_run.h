// Runs a scenario in-process into a fresh directory and reads its trajectory back.
#pragma once
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/io/output_dir.h"
#include "sim/runner/run.h"
#include "tests/support/test_paths.h"

namespace mocaman::test {

struct Trajectory {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int col(const std::string& name) const {
    for (size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    return -1;
  }
  double at(size_t row, const std::string& name) const { return rows.at(row).at(static_cast<size_t>(col(name))); }
  // Row whose time is closest to t.
  size_t rowAt(double t) const {
    size_t best = 0;
    for (size_t i = 0; i < rows.size(); ++i)
      if (std::abs(rows[i][0] - t) < std::abs(rows[best][0] - t)) best = i;
    return best;
  }
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline Trajectory readTrajectory(const std::string& path) {
  Trajectory t;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) t.columns.push_back(c);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) row.push_back(std::stod(c));
    t.rows.push_back(row);
  }
  return t;
}

inline std::string freshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/mocaman_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

// Loads `scenario_file` (relative to the source tree) with overrides, runs it into `dir`.
inline RunResult runScenario(const std::string& scenario_file, const std::string& dir,
                             const ScenarioOverrides& ov = {}) {
  const Scenario sc = loadScenario(src(scenario_file), ov);
  prepareOutputDir(dir, true);
  RunOptions opt;
  opt.output_dir = dir;
  Run run(sc, opt);
  return run.execute();
}

}  // namespace mocaman::test
