// The external human (`human.kind: external`): a hand set from outside goes through the same
// handle, F/T and button-board path as the scripted human's. Cross-checks: a constant wrench set
// once equals a script's `push` step, and a tick-by-tick replay of a scripted human's output
// (presses, hand impedance, push) is the scripted run, to the bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/support/scenario_run.h"

namespace mocaman {
namespace {

// A push of 10 N along world x from t = 0, the admittance on from the start.
const char* kPushHeader = R"(
name: push_x
model: ../sim/tasks/painting/painting_cell.xml
duration_s: 2.0
log: {rate_hz: 1000}
controller:
  gains: gains/default.yaml
  modes: {initial_admittance: true}
)";

Scenario scenarioText(const std::string& human_block) {
  return parseScenario(YAML::Load(std::string(kPushHeader) + human_block), test::src("scenarios/push_x.yaml"), {});
}

struct Recorded {
  std::vector<std::string> columns;
  std::vector<double> rows;
  std::vector<HumanOutput> outputs;  // the hand's output, tick by tick
  std::vector<EventLine> events;
};

// Runs one tick at a time; before each tick `feed(tick, run)` may set the external hand.
template <class Feed>
Recorded stepRun(const Scenario& sc, const std::string& dir, Feed feed) {
  prepareOutputDir(dir, true);
  RunOptions opt;
  opt.output_dir = dir;
  opt.keep_in_memory = true;
  Run run(sc, opt);
  run.start();
  Recorded rec;
  for (long k = 0;; ++k) {
    feed(k, run);
    const bool more = run.advance(1);
    rec.outputs.push_back(run.humanOutput());
    if (!more) break;
  }
  const RunResult r = run.finish();
  EXPECT_EQ(r.exit_code, 0) << r.failure;
  rec.columns = run.trajectory().names();
  rec.rows = run.trajectory().rows();
  rec.events = run.events().lines();
  return rec;
}

TEST(ExternalHuman, ConstantPushAlongXIsThePushStep) {
  const Scenario scripted = scenarioText("human:\n  script:\n    - push: {force_N: [10, 0, 0], duration_s: 2.0}\n");
  const Scenario external = scenarioText("human: {kind: external}\n");
  const std::string dir_s = test::freshDir("ext_push_scripted"), dir_e = test::freshDir("ext_push_external");
  const Recorded s = stepRun(scripted, dir_s, [](long, mocaman::Run&) {});
  ExternalHandInput in;
  in.force_N = Vec3(10, 0, 0);
  const Recorded e = stepRun(external, dir_e, [&](long k, mocaman::Run& run) {
    if (k == 0) run.setHandInput(in);  // held from then on
  });
  ASSERT_EQ(s.columns, e.columns);
  ASSERT_EQ(s.rows.size(), e.rows.size());
  EXPECT_TRUE(s.rows == e.rows) << "the in-memory trajectories differ";
  EXPECT_EQ(test::readFile(dir_s + "/trajectory.csv"), test::readFile(dir_e + "/trajectory.csv"));
  // and the push moved the robot along x (an ignored input would leave it standing)
  const size_t n = s.columns.size(), last = e.rows.size() / n - 1;
  const auto col = [&](const char* name) {
    return static_cast<size_t>(std::find(e.columns.begin(), e.columns.end(), name) - e.columns.begin());
  };
  EXPECT_GT(e.rows[last * n + col("tcp_x_m")] - e.rows[col("tcp_x_m")], 0.05);
  EXPECT_DOUBLE_EQ(e.rows[last * n + col("human_fx_N")], 10.0);
}

TEST(ExternalHuman, ReplayOfTheScriptedHandIsTheScriptedRun) {
  // push.yaml's sequence along x: press button 1 (pins through the board), hold with the hand
  // impedance, push, hold again: the external hand replays the scripted hand's output.
  ScenarioOverrides ov;
  ov.set = {"human.script.2.push.force_N=[10, 0, 0]"};
  ov.log_rate_hz = 1000;
  const Scenario scripted = loadScenario(test::src("scenarios/push.yaml"), ov);
  Scenario external = scripted;
  external.human.kind = HumanKind::kExternal;
  external.human.script.clear();
  const Recorded s = stepRun(scripted, test::freshDir("ext_replay_scripted"), [](long, mocaman::Run&) {});
  const Recorded e = stepRun(external, test::freshDir("ext_replay_external"), [&](long k, mocaman::Run& run) {
    const HumanOutput& h = s.outputs.at(static_cast<size_t>(k));
    run.setHandInput(ExternalHandInput{h.force_N, h.moment_Nm, h.pins, h.spray_on});
  });
  ASSERT_EQ(s.columns, e.columns);
  ASSERT_EQ(s.rows.size(), e.rows.size());
  // Every column but the scripted hand's intention (the external hand's target is the handle).
  const size_t n = s.columns.size();
  size_t compared = 0;
  for (size_t c = 0; c < n; ++c) {
    if (s.columns[c].rfind("hand_target_", 0) == 0) continue;
    for (size_t i = c; i < s.rows.size(); i += n)
      ASSERT_EQ(s.rows[i], e.rows[i]) << s.columns[c] << " at row " << i / n;
    ++compared;
  }
  EXPECT_EQ(compared, n - 3);
  // The board's messages and the modes they switched, at the same times.
  auto board = [](const std::vector<EventLine>& ev) {
    std::vector<std::string> out;
    for (const EventLine& l : ev)
      if (std::string(l.kind) == "message" || l.kind == "mode" || l.kind == "button_down")
        out.push_back(std::to_string(l.time_s) + " " + l.kind + " " + l.detail);
    return out;
  };
  const std::vector<std::string> bs = board(s.events), be = board(e.events);
  EXPECT_EQ(bs, be);
  EXPECT_EQ(std::count_if(be.begin(), be.end(),
                          [](const std::string& l) { return l.find("mode admittance_on") != std::string::npos; }),
            1)
      << "button 1 through the external pins switches the admittance on";
}

TEST(ExternalHuman, ScenarioAndApiErrors) {
  try {
    scenarioText("human:\n  kind: external\n  script:\n    - wait: {duration_s: 1}\n");
    FAIL() << "an external human with a script was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'human.script': an external human has no script"), std::string::npos)
        << e.what();
  }
  try {
    scenarioText("human: {kind: puppet}\n");
    FAIL() << "an unknown kind was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'human.kind': must be scripted, external or recorded (got 'puppet')"),
              std::string::npos)
        << e.what();
  }
  mocaman::Run scripted(scenarioText("human: {}\n"), RunOptions{});
  EXPECT_THROW(scripted.setHandInput(ExternalHandInput{}), std::logic_error);
  mocaman::Run external(scenarioText("human: {kind: external}\n"), RunOptions{});
  ExternalHandInput bad;
  bad.force_N.x() = std::nan("");
  EXPECT_THROW(external.setHandInput(bad), std::invalid_argument);
}

}  // namespace
}  // namespace mocaman
