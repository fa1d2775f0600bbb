// No heap allocation on the 1 kHz path of the whole closed loop (human, drivers, controller,
// world, painter, trajectory logging, physics): a counting global operator new, switched on by a
// run observer for one second of steady pushing (no script, mode or grasp events in it).
#include <gtest/gtest.h>

#include "tests/support/counting_allocator.h"
#include "tests/support/scenario_run.h"

namespace mocaman {
namespace {

struct CountWindow : RunObserver {
  double from_s, to_s;
  long steps = 0;
  CountWindow(double a, double b) : from_s(a), to_s(b) {}
  void onStep(const StepSnapshot& snap) override {
    const bool on = snap.time_s >= from_s && snap.time_s < to_s;
    test::setCountingAllocations(on);
    steps += on;
  }
};

TEST(ClosedLoopAllocation, TheWholeLoopAllocatesNothingPerTick) {
  const std::string dir = test::freshDir("alloc");
  const Scenario sc = loadScenario(test::src("scenarios/push.yaml"));  // the push runs from 0.8 to 2.3 s
  prepareOutputDir(dir, true);
  CountWindow window(1.0, 2.0);
  RunOptions opt;
  opt.output_dir = dir;  // trajectory and events logged as in a user's run
  opt.observer = &window;
  mocaman::Run run(sc, opt);
  test::startCountingAllocations();
  test::setCountingAllocations(false);  // the observer opens the window
  const RunResult r = run.execute();
  const long in_window = test::stopCountingAllocations();
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NEAR(static_cast<double>(window.steps), 1000.0, 1.0);
  EXPECT_EQ(in_window, 0);
  // the counter is live: one allocation is seen
  test::startCountingAllocations();
  std::vector<double>* probe = new std::vector<double>(3);
  EXPECT_GE(test::stopCountingAllocations(), 1);
  delete probe;
}

// With contacts and the held tool (the sprayer rests on its stand after the grasp at 2.53 s) and
// the biomechanical worker's arm, muscles and grip: nothing allocated per tick. (Events format
// text when they happen; the window 2.6-3.0 s has none.)
TEST(ClosedLoopAllocation, ContactsFirmwareAndTheWorkerAllocateNothingPerTick) {
  const std::string dir = test::freshDir("alloc_worker");
  ScenarioOverrides ov;
  ov.set = {"human.subject=../scenarios/subjects/s2.yaml"};
  const Scenario sc = loadScenario(test::src("scenarios/buttons.yaml"), ov);
  prepareOutputDir(dir, true);
  CountWindow window(2.6, 3.0);
  RunOptions opt;
  opt.output_dir = dir;
  opt.observer = &window;
  mocaman::Run run(sc, opt);
  test::startCountingAllocations();
  test::setCountingAllocations(false);
  const RunResult r = run.execute();
  const long in_window = test::stopCountingAllocations();
  EXPECT_NE(r.exit_code, 3) << r.failure;
  EXPECT_GT(r.metric("contacts.count"), 0.0);
  EXPECT_NEAR(static_cast<double>(window.steps), 400.0, 1.0);
  EXPECT_EQ(in_window, 0);
}

}  // namespace
}  // namespace mocaman
