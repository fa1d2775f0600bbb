// The biomechanical worker in the closed loop: six subjects paint the paper's paths through
// MOCA-MAN with their physical right arm, the hand never leaves the handle, the load proxies are
// reported, the reaction time matters, and runs repeat byte for byte.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "sim/analysis/xcorr.h"
#include "tests/support/scenario_run.h"

namespace mocaman {
namespace {

RunResult paint(const std::string& subject, const std::string& dir, std::vector<std::string> set = {}) {
  ScenarioOverrides ov;
  ov.set = std::move(set);
  ov.set.push_back("human.subject=subjects/" + subject + ".yaml");
  return test::runScenario("scenarios/painting.yaml", dir, ov);
}

TEST(Worker, SixSubjectsPaintThePathsAndTheirHandStaysOnTheHandle) {
  std::vector<RunResult> results(6);
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i; (i = next++) < 6;)
      results[i] = paint("s" + std::to_string(i + 1), test::freshDir("worker_s" + std::to_string(i + 1)));
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE("s" + std::to_string(i + 1));
    const RunResult& r = results[i];
    EXPECT_EQ(r.exit_code, 0) << r.failure;
    EXPECT_GE(r.metric("paint.path1.coverage"), 0.9);
    EXPECT_GE(r.metric("paint.path2.coverage"), 0.9);
    const double sh = r.metric("worker.shoulder_flex_pct_mvc.mean"), el = r.metric("worker.elbow_flex_pct_mvc.mean");
    std::printf("s%d: shoulder flexion %.1f %% MVC mean (%.1f max), elbow %.1f %% (%.1f)\n", i + 1, sh,
                r.metric("worker.shoulder_flex_pct_mvc.max"), el, r.metric("worker.elbow_flex_pct_mvc.max"));
    EXPECT_GT(sh, 0.5);
    EXPECT_LT(r.metric("worker.shoulder_flex_pct_mvc.max"), 100.0);
    // per phase: both phases happened, and each phase's peak is at most the run's
    for (const char* phase : {"locomotion", "painting"}) {
      const double peak = r.metric(std::string("worker.shoulder_flex_pct_mvc.") + phase + ".max");
      EXPECT_GT(r.metric(std::string("worker.shoulder_flex_pct_mvc.") + phase + ".mean"), 0.0) << phase;
      EXPECT_LE(peak, r.metric("worker.shoulder_flex_pct_mvc.max")) << phase;
    }
  }
  // The hand on the handle: the grip coupling (3000 N/m) never stretches beyond 2 cm.
  const test::Trajectory tr = test::readTrajectory(::testing::TempDir() + "/mocaman_worker_s1/trajectory.csv");
  double stretch = 0;
  for (size_t k = 0; k < tr.rows.size(); ++k)
    stretch = std::max(
        stretch,
        std::hypot(tr.at(k, "worker_grip_fx_N"), tr.at(k, "worker_grip_fy_N"), tr.at(k, "worker_grip_fz_N")) / 3000.0);
  EXPECT_LT(stretch, 0.02);
  // The legs: they stride while the robot is walked, and stand still once the work is done (the
  // last seconds of the script: the worker waits). While painting the worker side-steps along the
  // paths beside the robot, so the knee moves there.
  double knee_lo = 1e9, knee_hi = -1e9, knee_walk_max = 0.0;
  for (size_t k = 0; k < tr.rows.size(); ++k) {
    const double knee = tr.at(k, "worker_knee_flex_r_rad");
    if (tr.rows[k][0] > tr.rows.back()[0] - 1.0) knee_lo = std::min(knee_lo, knee), knee_hi = std::max(knee_hi, knee);
    if (tr.at(k, "priority") > 0.5) knee_walk_max = std::max(knee_walk_max, knee);
  }
  EXPECT_GT(knee_walk_max, 0.8);       // rad: the swing phase's ~60 deg
  EXPECT_LT(knee_hi - knee_lo, 1e-3);  // rad: standing
}

TEST(Worker, AReactionTimeOf150MsWorsensThePaintAgainstZero) {
  const RunResult late = paint("s1", test::freshDir("worker_rt150"), {"human.reaction_delay_s=0.15"});
  const RunResult now = paint("s1", test::freshDir("worker_rt0"), {"human.reaction_delay_s=0"});
  const double dev_late = late.metric("paint.path1.mean_deviation_m") + late.metric("paint.path2.mean_deviation_m");
  const double dev_now = now.metric("paint.path1.mean_deviation_m") + now.metric("paint.path2.mean_deviation_m");
  std::printf("mean paint deviation: %.2f mm at 150 ms, %.2f mm at 0 ms\n", 500 * dev_late, 500 * dev_now);
  EXPECT_GT(dev_late, 1.05 * dev_now);
  EXPECT_EQ(late.exit_code, 0) << late.failure;
}

// s1 preferring to walk at 0.6 m/s: on the clock its plan runs ahead of what the robot can follow
// (a reflex stops the run, or the paint misses); force-paced it slows down to what it feels, paints
// both paths within the task's force limit, and reports that it walked slower than it wished.
TEST(Worker, AFastWalkerForcePacedSlowsDownAndPaints) {
  const std::string fast =
      "human.subject={name: s1, sex: male, height_m: 1.84, mass_kg: 86, endpoint_stiffness_N_per_m: 300, "
      "reaction_time_s: 0.15, motor_noise: 0.02, walking_speed_mps: 0.6, painting_speed_mps: 0.1}";
  const std::vector<std::string> own_pace = {fast, "human.subject_speeds=true", "duration_s=200",
                                             "end_after_script_s=1"};
  ScenarioOverrides force_ov, clock_ov;
  force_ov.set = own_pace;
  clock_ov.set = own_pace;
  clock_ov.set.push_back("human.pacing=clock");
  RunResult forced, clocked;
  std::thread a(
      [&] { forced = test::runScenario("scenarios/painting.yaml", test::freshDir("worker_fast_force"), force_ov); });
  clocked = test::runScenario("scenarios/painting.yaml", test::freshDir("worker_fast_clock"), clock_ov);
  a.join();
  std::printf(
      "0.6 m/s force-paced: exit %d, coverage %.3f / %.3f, peak %.1f N, pace ratio %.3f, guidance %.1f N "
      "mean\n",
      forced.exit_code, forced.metric("paint.path1.coverage"), forced.metric("paint.path2.coverage"),
      forced.metric("human.max_force_N"), forced.metric("worker.pace_ratio.locomotion"),
      forced.metric("worker.guidance_force_N.mean"));
  EXPECT_EQ(forced.exit_code, 0) << forced.failure;
  EXPECT_GE(forced.metric("paint.path1.coverage"), 0.9);
  EXPECT_GE(forced.metric("paint.path2.coverage"), 0.9);
  EXPECT_LE(forced.metric("human.max_force_N"), 60.0);
  EXPECT_EQ(forced.metric("safety.reflexes"), 0.0);
  EXPECT_LT(forced.metric("worker.pace_ratio.locomotion"), 0.9);
  EXPECT_GT(forced.metric("worker.pace_ratio.locomotion"), 0.0);
  EXPECT_LE(forced.metric("worker.guidance_force_N.max"), forced.metric("human.max_force_N") + 1e-9);
  // on the clock the same worker does not make it, and its pace is the preferred one throughout
  EXPECT_NE(clocked.exit_code, 0);
  EXPECT_EQ(clocked.metric("worker.pace_ratio.locomotion"), 1.0);
}

// Two trials of s1 (seeds 1 and 2) draw their own plans: their elbow patterns differ more than
// the motor noise alone makes them (r* < 0.995) and stay within Wren et al.'s within-subject
// range between trials (r* >= 0.90).
TEST(Worker, TwoTrialsOfOneSubjectDiffer) {
  const std::string a = test::freshDir("worker_trial_1"), b = test::freshDir("worker_trial_2");
  std::thread other([&] { paint("s1", a, {"seed=1"}); });
  paint("s1", b, {"seed=2"});
  other.join();
  const SeriesWindow ea = readSeries(a + "/trajectory.csv", "worker_elbow_flex_rad", 0.0, 1e9);
  const SeriesWindow eb = readSeries(b + "/trajectory.csv", "worker_elbow_flex_rad", 0.0, 1e9);
  const XcorrResult x = crossCorrelate(timeNormalise(ea.t, ea.y), timeNormalise(eb.t, eb.y));
  std::printf("two trials of s1: r*_EL %.4f at lag %.3f\n", x.r_star, x.tau_norm);
  EXPECT_LT(x.r_star, 0.995);
  EXPECT_GE(x.r_star, 0.90);
}

TEST(Worker, SameSeedSameBytes) {
  const std::string a = test::freshDir("worker_det_a"), b = test::freshDir("worker_det_b");
  paint("s4", a, {"duration_s=12"});
  paint("s4", b, {"duration_s=12"});
  const std::string ta = test::readFile(a + "/trajectory.csv");
  EXPECT_GT(ta.size(), 1000u);
  EXPECT_EQ(ta, test::readFile(b + "/trajectory.csv"));
}

}  // namespace
}  // namespace mocaman
