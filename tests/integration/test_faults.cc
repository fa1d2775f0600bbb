// The fault matrix: every fault kind at a moment of walking and one of painting. None may make the
// run diverge or trip a reflex; the run and its logs reach the end; the fault is in the events;
// and the outcome is the one docs/reliability.md promises for that kind.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "tests/support/scenario_run.h"

namespace mocaman {
namespace {

enum class Outcome { kSafeHold, kIgnored, kParkedBase, kOneToggle };

struct FaultCase {
  const char* kind;
  const char* fields;  // extra YAML fields
  double duration_s;
  Outcome outcome;
};

const FaultCase kCases[] = {
    {"ft_dropout", "", 0.5, Outcome::kSafeHold},
    {"ft_nan", "", 0.2, Outcome::kSafeHold},
    {"ft_saturation", ", channel: 2", 0.2, Outcome::kSafeHold},
    {"ft_bias", ", magnitude: 3.0, mode: step", 2.0, Outcome::kIgnored},
    {"ft_noise_burst", ", magnitude: 2.0", 1.0, Outcome::kIgnored},
    {"board_loss", "", 1.0, Outcome::kIgnored},
    {"board_duplicate", "", 1.0, Outcome::kIgnored},
    {"button_stuck", ", button: 2", 0.5, Outcome::kOneToggle},
    {"board_disconnect", "", 1.0, Outcome::kIgnored},
    {"odometry_dropout", "", 0.5, Outcome::kParkedBase},
    {"command_loss", "", 0.01, Outcome::kIgnored},
    {"base_delay_spike", ", extra_periods: 5", 1.0, Outcome::kIgnored},
};
const double kMoments[] = {9.0, 30.0};  // walking to the wall; spraying path 1

struct CaseResult {
  std::string name, dir;
  RunResult run;
  double at_s = 0, end_s = 0;
  const FaultCase* c = nullptr;
};

int countOf(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(FaultMatrix, EveryFaultKindWhileWalkingAndWhilePainting) {
  std::vector<CaseResult> results;
  for (const FaultCase& c : kCases)
    for (double at : kMoments) {
      CaseResult r;
      r.c = &c;
      r.at_s = at;
      r.end_s = at + 3.0;
      r.name = std::string(c.kind) + "@" + std::to_string(static_cast<int>(at));
      r.dir = test::freshDir("fault_" + r.name);
      results.push_back(r);
    }
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i; (i = next++) < results.size();) {
      CaseResult& r = results[i];
      ScenarioOverrides ov;
      ov.set = {"duration_s=" + std::to_string(r.end_s),
                "faults=[{kind: " + std::string(r.c->kind) + ", at_s: " + std::to_string(r.at_s) +
                    ", duration_s: " + std::to_string(r.c->duration_s) + r.c->fields + "}]"};
      ov.log_rate_hz = 100;
      r.run = test::runScenario("scenarios/painting.yaml", r.dir, ov);
    }
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();

  for (const CaseResult& r : results) {
    SCOPED_TRACE(r.name);
    EXPECT_NE(r.run.exit_code, 3) << r.run.failure;
    EXPECT_EQ(r.run.metric("safety.reflexes"), 0.0);
    EXPECT_NEAR(r.run.metric("duration_s"), r.end_s, 1e-6);
    const std::string ev = test::readFile(r.dir + "/events.csv");
    EXPECT_EQ(countOf(ev, ",fault_start," + std::string(r.c->kind)), 1);
    EXPECT_EQ(countOf(ev, ",fault_end," + std::string(r.c->kind)), 1);
    const test::Trajectory tr = test::readTrajectory(r.dir + "/trajectory.csv");
    ASSERT_FALSE(tr.rows.empty());
    EXPECT_NEAR(tr.rows.back()[0], r.end_s - 0.01, 0.011);  // complete to the end
    const double admittance_end = tr.at(tr.rows.size() - 1, "admittance_on");
    const int controller_faults = countOf(ev, ",fault,");
    switch (r.c->outcome) {
      case Outcome::kSafeHold:  // the controller faults, switches the admittance off, holds
        EXPECT_EQ(controller_faults, 1);
        EXPECT_EQ(admittance_end, 0.0);
        break;
      case Outcome::kParkedBase: {  // stale odometry: the base brakes at its 0.6 m/s^2; the arm goes on
        EXPECT_GE(controller_faults, 1);
        EXPECT_EQ(admittance_end, 1.0);
        auto speed = [&](double t) {
          const size_t i = tr.rowAt(t);
          return std::hypot(tr.at(i, "base_cmd_vx_mps"), tr.at(i, "base_cmd_vy_mps"));
        };
        const double detected = r.at_s + 0.1 + 0.02;  // timeout, then the next 50 Hz period
        const double braking_s = r.at_s + r.c->duration_s - 0.01 - detected;
        EXPECT_LE(speed(r.at_s + r.c->duration_s - 0.01), std::max(0.0, speed(detected) - 0.6 * braking_s) + 0.02);
        break;
      }
      case Outcome::kOneToggle:  // a stuck button is one press, never a stream of them
        EXPECT_EQ(controller_faults, 0);
        EXPECT_EQ(countOf(ev.substr(ev.find(",fault_start,")), ",mode,behaviour_"), 1);
        break;
      case Outcome::kIgnored:
        EXPECT_EQ(controller_faults, 0);
        EXPECT_EQ(admittance_end, 1.0);
        break;
    }
  }
}

TEST(FaultMatrix, BadFaultSpecsAreOneLineErrors) {
  auto error = [](const std::string& faults) {
    ScenarioOverrides ov;
    ov.set = {"faults=" + faults};
    try {
      loadScenario(test::src("scenarios/push.yaml"), ov);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("[{kind: ft_melt, at_s: 1}]").find("field 'faults.0.kind': unknown fault 'ft_melt'"),
            std::string::npos);
  EXPECT_NE(error("[{kind: ft_nan}]").find("field 'faults.0.at_s': missing required field"), std::string::npos);
  EXPECT_NE(error("[{kind: ft_nan, at_s: 1, button: 2}]").find("field 'faults.0.button': unknown field"),
            std::string::npos);
  EXPECT_NE(error("[{kind: button_stuck, at_s: 1, button: 7}]").find("unknown button 7"), std::string::npos);
}

}  // namespace
}  // namespace mocaman
