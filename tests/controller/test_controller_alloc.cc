// No heap allocation on the 1 kHz path: a counting global operator new around update().
#include <gtest/gtest.h>

#include "tests/support/controller_rig.h"
#include "tests/support/counting_allocator.h"

namespace mocaman {
namespace {

TEST(ControllerAllocation, UpdateAllocatesNothingPerTick) {
  test::ControllerRig rig;
  rig.run(50);  // warm-up
  rig.human_force_world = Vec3(10, -5, 2);
  test::startCountingAllocations();
  // admittance on, priority, behaviour and gripper switches, tare-free pushes: 3 s of ticks
  for (int button : {1, 4, 2, 3}) rig.press(button);
  rig.run(2000);
  EXPECT_EQ(test::stopCountingAllocations(), 0);
  EXPECT_TRUE(rig.ctrl->status().admittance_on);  // the switches really happened
  EXPECT_EQ(rig.ctrl->status().priority, Priority::kLocomotion);
}

}  // namespace
}  // namespace mocaman
