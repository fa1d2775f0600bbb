// No heap allocation on the 1 kHz path: a counting global operator new around update().
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/support/controller_rig.h"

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

TEST(ControllerAllocation, UpdateAllocatesNothingPerTick) {
  test::ControllerRig rig;
  rig.run(50);  // warm-up
  rig.human_force_world = Vec3(10, -5, 2);
  g_allocations = 0;
  g_counting = true;
  // admittance on, priority, behaviour and gripper switches, tare-free pushes: 3 s of ticks
  for (int button : {1, 4, 2, 3}) rig.press(button);
  rig.run(2000);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(rig.ctrl->status().admittance_on);  // the switches really happened
  EXPECT_EQ(rig.ctrl->status().priority, Priority::kLocomotion);
}

}  // namespace
}  // namespace mocaman
