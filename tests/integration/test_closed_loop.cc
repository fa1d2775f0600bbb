// Closed-loop behaviour on short scenarios: the step response through the whole loop, the
// loco-motion priority, the button sequence, determinism and divergence handling.
#include <gtest/gtest.h>

#include "tests/support/scenario_run.h"

namespace mocaman {
namespace {

// Both laws: the paper's (damping on the absolute tcp velocity) and the default (on the tracking
// error). The reference is the same closed form under either; the tcp tracks its velocity once it
// moves steadily. Under the paper's law the tcp lags the reference, under the default it leads it
// (the push acts on the arm physically and no absolute damping balances it), and that lead's
// transient settles more slowly (about 0.8 s against 0.5 s) as the base takes its share.
TEST(ClosedLoop, ConstantPushFollowsTheAdmittanceResponse) {
  struct Law {
    const char* gains;
    double settle_s;
    double lead_sign;  // the sign of (tcp - x_d) along the push, late in it
  };
  for (const Law law : {Law{"scenarios/gains/paper.yaml", 0.5, -1.0}, Law{"scenarios/gains/default.yaml", 0.8, 1.0}}) {
    SCOPED_TRACE(law.gains);
    const std::string dir = test::freshDir("push");
    ScenarioOverrides ov;
    ov.log_rate_hz = 1000;
    ov.gains = test::src(law.gains);
    const RunResult r = test::runScenario("scenarios/push.yaml", dir, ov);
    ASSERT_EQ(r.exit_code, 0) << r.failure;
    const test::Trajectory tr = test::readTrajectory(dir + "/trajectory.csv");
    const ControllerConfig cfg = loadControllerConfig(test::src(law.gains));
    // The push starts when script step 2 starts: press (0.3 s) + wait (0.5 s).
    const double t0 = 0.8, L = cfg.modes.behaviours[1].inertia(1), D = cfg.modes.behaviours[1].damping(1);
    const double f = 10.0 - cfg.wrench.deadband_force_N;  // what the estimator passes on
    const double v_ss = f / D;
    const double tau_a = L / D;
    const double tau_f = 1.0 / (2 * M_PI * cfg.wrench.lowpass_cutoff_hz);
    double worst_ref = 0.0, worst_tcp_ss = 0.0;
    for (double t = t0; t < t0 + 1.5; t += 0.001) {
      const size_t i = tr.rowAt(t);
      const double v = v_ss * (1.0 - std::exp(-(t - t0) / tau_a));
      // x_d: the admittance driven by the low-passed force. A first-order filter of time constant
      // tau_f before a first-order lag tau_a moves the response by at most v_ss tau_f / tau_a.
      worst_ref = std::max(worst_ref, std::abs(tr.at(i, "xd_vy_mps") - v));
      // the tcp, once x_d moves steadily: what remains is the base taking over part of the motion
      // while the arm reconfigures: 5 %.
      if (t > t0 + law.settle_s) worst_tcp_ss = std::max(worst_tcp_ss, std::abs(tr.at(i, "tcp_vy_mps") - v_ss));
    }
    EXPECT_LE(worst_ref, v_ss * tau_f / tau_a);
    EXPECT_LE(worst_tcp_ss, 0.05 * v_ss);
    const size_t late = tr.rowAt(t0 + 1.4);
    EXPECT_NEAR(tr.at(late, "xd_vy_mps"), v_ss, 0.01 * v_ss);
    EXPECT_GT(law.lead_sign * (tr.at(late, "tcp_y_m") - tr.at(late, "xd_y_m")), 0.002);
    // and it moves along the push only
    EXPECT_LT(std::abs(tr.at(late, "xd_vx_mps")), 0.05 * v_ss);
  }
}

// Base and arm shares of the same push, with the robot in `priority` mode.
std::pair<double, double> baseAndArmMotion(bool locomotion, bool weighted_human = false) {
  ScenarioOverrides ov;
  if (locomotion) ov.set = {"controller.modes.initial_priority=locomotion"};
  if (weighted_human) ov.set.push_back("controller.whole_body.weighted_human_wrench=true");
  const std::string dir =
      test::freshDir(std::string(locomotion ? "share_loco" : "share_manip") + (weighted_human ? "_w" : ""));
  const RunResult r = test::runScenario("scenarios/push.yaml", dir, ov);
  EXPECT_EQ(r.exit_code, 0);
  const test::Trajectory tr = test::readTrajectory(dir + "/trajectory.csv");
  const size_t a = tr.rowAt(0.8), b = tr.rowAt(2.3);
  const Vec3 base_a(tr.at(a, "base_x_m"), tr.at(a, "base_y_m"), 0),
      base_b(tr.at(b, "base_x_m"), tr.at(b, "base_y_m"), 0);
  const Vec3 tcp_a(tr.at(a, "tcp_x_m"), tr.at(a, "tcp_y_m"), 0), tcp_b(tr.at(b, "tcp_x_m"), tr.at(b, "tcp_y_m"), 0);
  const double base = (base_b - base_a).norm();
  const double arm = ((tcp_b - base_b) - (tcp_a - base_a)).norm();  // tcp relative to the base
  return {base, arm};
}

// With the human's wrench distributed by H too, each priority does what the paper sets it for.
TEST(ClosedLoop, ManipulationMovesTheArmMoreAndLocomotionTheBase) {
  const auto [base_m, arm_m] = baseAndArmMotion(false, true);
  const auto [base_l, arm_l] = baseAndArmMotion(true, true);
  std::printf("manipulation: base %.3f m, arm %.3f m; locomotion: base %.3f m, arm %.3f m\n", base_m, arm_m, base_l,
              arm_l);
  EXPECT_GT(arm_m, 3 * base_m);
  EXPECT_GT(base_l, 2 * arm_l);
}

// The paper's law and the default: tau_m^ext reaches the base unweighted, so even in manipulation the base takes
// a large part of a push (docs/control-law.md); locomotion still moves it more.
TEST(ClosedLoop, PaperLawLetsTheHumansWrenchMoveTheBaseInEitherPriority) {
  const auto [base_m, arm_m] = baseAndArmMotion(false);
  const auto [base_l, arm_l] = baseAndArmMotion(true);
  std::printf("paper law: manipulation: base %.3f m, arm %.3f m; locomotion: base %.3f m, arm %.3f m\n", base_m, arm_m,
              base_l, arm_l);
  EXPECT_GT(base_l, 1.5 * base_m);
  EXPECT_GT(base_m, 0.5 * arm_m);
}

TEST(ClosedLoop, ButtonScenarioGivesExactlyTheExpectedModeSequence) {
  const std::string dir = test::freshDir("buttons");
  const RunResult r = test::runScenario("scenarios/buttons.yaml", dir);
  EXPECT_EQ(r.exit_code, 0);
  std::vector<std::string> modes;
  std::stringstream events(test::readFile(dir + "/events.csv"));
  for (std::string line; std::getline(events, line);) {
    const auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
    if (line.substr(c1 + 1, c2 - c1 - 1) == "mode") modes.push_back(line.substr(c2 + 1));
  }
  const std::vector<std::string> expected = {"admittance_on",    "behaviour_high", "behaviour_low",
                                             "behaviour_medium", "locomotion",     "gripper_close",
                                             "gripper_open",     "manipulation",   "admittance_off"};
  EXPECT_EQ(modes, expected);
}

TEST(ClosedLoop, SameScenarioAndSeedGiveByteIdenticalTrajectories) {
  const std::string a = test::freshDir("det_a"), b = test::freshDir("det_b"), c = test::freshDir("det_c");
  test::runScenario("scenarios/push.yaml", a);
  test::runScenario("scenarios/push.yaml", b);
  ScenarioOverrides other;
  other.seed = 7;
  test::runScenario("scenarios/push.yaml", c, other);
  const std::string ta = test::readFile(a + "/trajectory.csv");
  EXPECT_GT(ta.size(), 1000u);
  EXPECT_EQ(ta, test::readFile(b + "/trajectory.csv"));
  EXPECT_NE(ta, test::readFile(c + "/trajectory.csv"));  // the seed drives the sensor noise
}

TEST(ClosedLoop, DivergenceExitsWithThreeAndKeepsThePartialTrajectory) {
  const std::string dir = test::freshDir("diverge");
  ScenarioOverrides ov;
  // An explicit hand spring far beyond what 1 ms steps can integrate.
  ov.set = {"human.stiffness_N_per_m=1e7", "human.force_limit_N=1e12", "human.damping_Ns_per_m=0",
            "safety.on_reflex=log"};  // the Panda would stop on a reflex first: let it diverge
  const RunResult r = test::runScenario("scenarios/push.yaml", dir, ov);
  EXPECT_EQ(r.exit_code, 3);
  const auto at = r.failure.find("diverged at t = ");
  ASSERT_NE(at, std::string::npos) << r.failure;
  const double t_fail = std::stod(r.failure.substr(at + 16));
  EXPECT_GT(t_fail, 0.01);  // the loop's clock, not MuJoCo's (it resets mjData on a bad qacc)
  EXPECT_LT(t_fail, 7.0);
  // the partial trajectory is kept, up to the failure
  const test::Trajectory tr = test::readTrajectory(dir + "/trajectory.csv");
  ASSERT_FALSE(tr.rows.empty());
  EXPECT_NEAR(tr.rows.back()[0], t_fail, 0.011);
  EXPECT_NE(test::readFile(dir + "/metrics.json").find("\"status\": \"failed\""), std::string::npos);
}

}  // namespace
}  // namespace mocaman
