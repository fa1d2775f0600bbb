// The paper's painting task end to end: both paths covered, no limit violations, the human force
// bounded, the base carried the arm to the wall.
#include <gtest/gtest.h>

#include "tests/support/scenario_run.h"

namespace mocaman {
namespace {

TEST(PaintingTask, MeetsThePapersTaskCriteria) {
  const std::string dir = test::freshDir("painting");
  const RunResult r = test::runScenario("scenarios/painting.yaml", dir);
  ASSERT_EQ(r.exit_code, 0) << r.failure << (r.failed_expectations.empty() ? "" : r.failed_expectations[0].text());
  EXPECT_GE(r.metric("paint.path1.coverage"), 0.9);
  EXPECT_GE(r.metric("paint.path2.coverage"), 0.9);
  EXPECT_GE(r.metric("paint.path1.passes"), 4);
  EXPECT_GE(r.metric("paint.path2.passes"), 4);
  EXPECT_LE(r.metric("human.max_force_N"), 60.0);
  EXPECT_GE(r.metric("base.travel_m"), 1.5);
  EXPECT_GE(r.metric("base.time_to_target_s"), 0.0);  // reached the floor target
  EXPECT_EQ(r.metric("limits.joint_violations"), 0);
  EXPECT_EQ(r.metric("limits.torque_violations"), 0);
  EXPECT_EQ(r.metric("grasp.count"), 1);
  EXPECT_LT(r.metric("paint.overspray_fraction"), 0.05);
  // The files a run writes exist, with units in the trajectory header.
  for (const char* f : {"trajectory.csv", "events.csv", "metrics.json", "scenario.resolved.yaml"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  const test::Trajectory traj = test::readTrajectory(dir + "/trajectory.csv");
  for (const char* c : {"time_s", "base_x_m", "q4_rad", "tcp_z_m", "xd_qw", "human_fx_N", "sensor_mz_Nm", "est_fy_N",
                        "tau7_Nm", "base_cmd_wz_radps", "admittance_on", "behaviour", "priority", "gripper_closed",
                        "button3", "paint_x_m", "mannequin_elbow_flex_rad"})
    EXPECT_GE(traj.col(c), 0) << c;
}

TEST(PaintingTask, ResolvedScenarioRepeatsTheRunExactly) {
  // scenario.resolved.yaml has every default filled in: running it gives the same trajectory.
  const std::string a = test::freshDir("resolved_a"), b = test::freshDir("resolved_b");
  ScenarioOverrides ov;
  ov.set = {"duration_s=8"};
  test::runScenario("scenarios/painting.yaml", a, ov);
  const Scenario again = loadScenario(a + "/scenario.resolved.yaml");
  prepareOutputDir(b, true);
  RunOptions opt;
  opt.output_dir = b;
  mocaman::Run(again, opt).execute();
  EXPECT_EQ(test::readFile(a + "/trajectory.csv"), test::readFile(b + "/trajectory.csv"));
}

}  // namespace
}  // namespace mocaman

namespace mocaman {
namespace {

TEST(PaintingTask, OtherSeedsChangeTheNoiseButStillMeetTheExpectations) {
  const std::string a = test::freshDir("painting_seed2"), b = test::freshDir("painting_seed3");
  ScenarioOverrides s2, s3;
  s2.seed = 2;
  s3.seed = 3;
  const RunResult r2 = test::runScenario("scenarios/painting.yaml", a, s2);
  const RunResult r3 = test::runScenario("scenarios/painting.yaml", b, s3);
  EXPECT_EQ(r2.exit_code, 0) << (r2.failed_expectations.empty() ? r2.failure : r2.failed_expectations[0].text());
  EXPECT_EQ(r3.exit_code, 0) << (r3.failed_expectations.empty() ? r3.failure : r3.failed_expectations[0].text());
  const test::Trajectory t2 = test::readTrajectory(a + "/trajectory.csv"),
                         t3 = test::readTrajectory(b + "/trajectory.csv");
  ASSERT_EQ(t2.rows.size(), t3.rows.size());
  EXPECT_NE(t2.at(100, "sensor_fx_N"), t3.at(100, "sensor_fx_N"));
}

}  // namespace
}  // namespace mocaman
