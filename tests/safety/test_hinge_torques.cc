// The firmware's external joint torques of the worker's wrench on the handle, by the hinges' axes
// and anchors, against MuJoCo's mj_applyFT (its Jacobian over the whole scene) at random arm
// postures and random wrenches.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "sim/safety/panda_firmware.h"
#include "sim/world/mj_handles.h"
#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

TEST(HingeTorques, EqualMujocosApplyFtOnTheArmAtRandomPosturesAndWrenches) {
  const MjModelPtr m = loadMjModel(test::src("sim/tasks/painting/painting_cell.xml"));
  MjDataPtr d(mj_makeData(m.get()));
  std::vector<int> joints, dofs;
  for (int i = 1; i <= 7; ++i) {
    joints.push_back(mjIdOrThrow(m.get(), mjOBJ_JOINT, "panda_joint" + std::to_string(i)));
    dofs.push_back(m->jnt_dofadr[joints.back()]);
  }
  const int handle = mjIdOrThrow(m.get(), mjOBJ_BODY, "handle");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<mjtNum> qfrc(static_cast<size_t>(m->nv));
  for (int trial = 0; trial < 100; ++trial) {
    for (size_t i = 0; i < joints.size(); ++i) d->qpos[m->jnt_qposadr[joints[i]]] = 2.0 * u(rng);
    mj_forward(m.get(), d.get());
    const Vec3 f(40 * u(rng), 40 * u(rng), 40 * u(rng)), mo(5 * u(rng), 5 * u(rng), 5 * u(rng));
    const Vec3 point = Eigen::Map<const Vec3>(d->xipos + 3 * handle);
    std::fill(qfrc.begin(), qfrc.end(), 0.0);
    mj_applyFT(m.get(), d.get(), f.data(), mo.data(), point.data(), handle, qfrc.data());
    const Vec7 tau = hingeTorquesOfWrench(d.get(), joints, point, f, mo);
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(tau(i), qfrc[static_cast<size_t>(dofs[i])], 1e-10) << trial << " " << i;
  }
}

}  // namespace
}  // namespace mocaman
