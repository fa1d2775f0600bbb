// Contacts and the Panda's reflexes in the closed loop: the wall, the arm pulled out of reach,
// the communication reflex, and the scenario timing rules.
#include <gtest/gtest.h>

#include "tests/support/scenario_run.h"

namespace mocaman {
namespace {

std::string events(const std::string& dir) { return test::readFile(dir + "/events.csv"); }

// Walking into the wall at 0.3 m/s: the fingers touch it first; the impact exceeds the 100 N
// Cartesian threshold within a few milliseconds and the Panda stops on cartesian_reflex (fx).
// The arm, then held by its brakes, does not go through the wall.
TEST(Safety, WalkingIntoTheWallTripsTheCartesianReflexAtTheWall) {
  for (const char* gains : {"default", "steering"}) {
    const std::string dir = test::freshDir(std::string("wall_") + gains);
    ScenarioOverrides ov;
    ov.gains = test::src(std::string("scenarios/gains/") + gains + ".yaml");
    const RunResult r = test::runScenario("tests/scenarios/walk_into_wall.yaml", dir, ov);
    std::printf("%s: %s, first contact %.3f s, reflex %.3f s, max contact %.0f N, penetration %.1f mm\n", gains,
                r.failure.c_str(), r.metric("contacts.first_time_s"), r.metric("safety.first_reflex_s"),
                r.metric("contacts.max_normal_force_N"), 1e3 * r.metric("contacts.max_penetration_m"));
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_EQ(r.failure, "reflex: cartesian_reflex (fx)");
    EXPECT_NE(events(dir).find(",contact,wall "), std::string::npos);
    EXPECT_NE(events(dir).find(",reflex,cartesian_reflex (fx)"), std::string::npos);
    const double contact = r.metric("contacts.first_time_s"), reflex = r.metric("safety.first_reflex_s");
    EXPECT_GE(reflex, contact);
    EXPECT_LT(reflex - contact, 0.02);
    EXPECT_LT(r.metric("contacts.max_normal_force_N"), 500.0);  // brakes slip: no rigid-arm impact spike
    EXPECT_LT(r.metric("contacts.max_penetration_m"), 0.015);   // MuJoCo's soft contact (solref 0.02 s)
    // the trajectory runs to the end of the brakes' settling, not further
    const test::Trajectory tr = test::readTrajectory(dir + "/trajectory.csv");
    EXPECT_NEAR(tr.rows.back()[0], reflex + 0.3, 0.02);
  }
}

TEST(Safety, PullingTheArmOutOfReachEndsOnANamedReflexWithThePartialTrajectory) {
  const std::string dir = test::freshDir("reach");
  const RunResult r = test::runScenario("tests/scenarios/pull_out_of_reach.yaml", dir);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.failure.rfind("reflex: joint_", 0), 0u) << r.failure;
  const test::Trajectory tr = test::readTrajectory(dir + "/trajectory.csv");
  ASSERT_GT(tr.rows.size(), 10u);
  EXPECT_LT(tr.rows.back()[0], 8.0);  // stopped long before the scenario's end
  EXPECT_NE(test::readFile(dir + "/metrics.json").find("\"failure\": \"reflex: joint_"), std::string::npos);
  // log mode: the same pull runs to the end and counts the reflexes instead
  ScenarioOverrides ov;
  ov.set = {"safety.on_reflex=log"};
  const RunResult logged = test::runScenario("tests/scenarios/pull_out_of_reach.yaml", test::freshDir("reach_log"), ov);
  EXPECT_NE(logged.exit_code, 3) << logged.failure;
  EXPECT_GE(logged.metric("safety.reflexes"), 1.0);
  EXPECT_NEAR(logged.metric("duration_s"), 9.0, 1e-6);
}

TEST(Safety, TwentyLostArmCommandsTripTheCommunicationReflexNineteenDoNot) {
  auto run = [](double duration_s) {
    ScenarioOverrides ov;
    ov.set = {"faults=[{at_s: 1.0, kind: command_loss, duration_s: " + std::to_string(duration_s) + "}]"};
    return test::runScenario("scenarios/push.yaml", test::freshDir("comm"), ov);
  };
  EXPECT_NE(run(0.019).exit_code, 3);
  const RunResult r = run(0.025);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.failure, "reflex: communication_constraints_violation (20 lost commands)");
}

std::string loadError(const std::vector<std::string>& set) {
  ScenarioOverrides ov;
  ov.set = set;
  try {
    Scenario sc = loadScenario(test::src("scenarios/painting.yaml"), ov);
    mocaman::Run run(sc, RunOptions{});
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Safety, ScriptTimingRulesAreEnforcedStaticallyWhereKnown) {
  // press (0.3 s) at 0, then a press placed at 5 s, then one at 5.1 s: the third may not start
  // before the second (at 5.0 s), fine; one at 4.0 s is in the past of the step before it.
  const std::string e = loadError(
      {"human.script.1={press: {button: 3, at_s: 5.0}}", "human.script.2={wait: {duration_s: 0.8, at_s: 4.0}}"});
  EXPECT_NE(e.find("--set human.script.2="), std::string::npos) << e;  // the step came from --set
  EXPECT_NE(e.find("field 'human.script.2.at_s': step in the past"), std::string::npos) << e;
  // the lower bound includes known durations: at 0.2 s the first press (0.3 s long) is still on,
  // which starts the next step when it ends (allowed); at_s before an earlier at_s is not
  EXPECT_EQ(loadError({"human.script.1={press: {button: 3, at_s: 0.2}}"}), "");
}

TEST(Safety, ScriptTimingRulesAreEnforcedAtTheStepWhenTheTimelineDependsOnTheWorld) {
  // Step 6 is the walk: its duration depends on the base (statically only >= 0.2 s), so step 8
  // may start at 10.5 s at the earliest. A step timed at 12 s passes that check, but the walk
  // really lasts ~6 s and step 8 starts near 16 s: step 9 is in its past, known only when reached.
  ScenarioOverrides ov;
  ov.set = {"human.script.9={press: {button: 4, at_s: 12.0}}"};
  const std::string dir = test::freshDir("timing");
  const RunResult r = test::runScenario("scenarios/painting.yaml", dir, ov);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.failure.find("field 'human.script.9.at_s': step in the past"), std::string::npos) << r.failure;
}

}  // namespace
}  // namespace mocaman
