// The second task: the runner, the human and the logs work through the Task interface alone.
#include <gtest/gtest.h>

#include "tests/support/scenario_run.h"

namespace mocaman {
namespace {

TEST(CarryTask, SprayerIsSetDownOnTheMarkAndReleased) {
  const std::string dir = test::freshDir("carry");
  const RunResult r = test::runScenario("scenarios/carry.yaml", dir);
  ASSERT_EQ(r.exit_code, 0) << r.failure;
  EXPECT_LT(r.metric("carry.dropoff_error_m"), 0.05);
  EXPECT_EQ(r.metric("carry.released"), 1.0);
  EXPECT_EQ(r.metric("grasp.count"), 1.0);
  // No painting metric: the task alone decides what is scored.
  EXPECT_TRUE(std::isnan(r.metric("paint.hits")));
  const test::Trajectory tr = test::readTrajectory(dir + "/trajectory.csv");
  EXPECT_LT(tr.col("paint_valid"), 0);
  ASSERT_GE(tr.col("tool_z_m"), 0);
  // At rest on the table top (0.90 m; the sprayer's grip centre sits 0.05 m above its base).
  const size_t end = tr.rows.size() - 1;
  EXPECT_NEAR(tr.at(end, "tool_z_m"), 0.95, 0.01);
  EXPECT_EQ(tr.at(end, "grasped"), 0.0);
}

TEST(CarryTask, TraceStepIsRefusedWithoutSurfacePaths) {
  ScenarioOverrides ov;
  ov.set = {"human.script.7={trace: {path: path1}}"};
  Scenario sc = loadScenario(test::src("scenarios/carry.yaml"), ov);
  try {
    mocaman::Run run(sc, RunOptions{});
    FAIL() << "a trace step in the carry task must be refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("carry.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown path 'path1'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mocaman
