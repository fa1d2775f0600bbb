// No heap allocation on the 1 kHz path of the whole closed loop (human, drivers, controller,
// world, painter, trajectory logging, physics): a counting global operator new, switched on by a
// run observer for one second of steady pushing (no script, mode or grasp events in it).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/support/scenario_run.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace mocaman {
namespace {

struct CountWindow : RunObserver {
  double from_s, to_s;
  long steps = 0;
  CountWindow(double a, double b) : from_s(a), to_s(b) {}
  void onStep(const Run&, double t) override {
    g_counting = t >= from_s && t < to_s;
    steps += g_counting;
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
  g_allocations = 0;
  const RunResult r = run.execute();
  g_counting = false;
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NEAR(static_cast<double>(window.steps), 1000.0, 1.0);
  EXPECT_EQ(g_allocations.load(), 0);
  // the counter is live: one allocation is seen
  g_counting = true;
  std::vector<double>* probe = new std::vector<double>(3);
  g_counting = false;
  EXPECT_GE(g_allocations.load(), 1);
  delete probe;
}

}  // namespace
}  // namespace mocaman
