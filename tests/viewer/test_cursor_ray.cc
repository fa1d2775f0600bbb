// The viewer's window-to-world geometry against MuJoCo's own picking: the point mjv_select finds
// under a viewport point lies on cursorRay's ray through that point, and projectPoint maps it
// back to the same viewport point.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include "sim/render/scene_camera.h"
#include "sim/render/scene_overlay.h"
#include "sim/viewer/cursor_ray.h"
#include "sim/viewer/hand_spring.h"
#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

struct Scene {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  mjvScene scn;
  mjvOption vopt = sceneVisualOptions();
  Scene() {
    char err[512] = "";
    m = mj_loadXML(test::scenePath().c_str(), nullptr, err, sizeof err);
    d = mj_makeData(m);
    mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "start"));
    mj_forward(m, d);
    mjv_defaultScene(&scn);
    mjv_makeScene(m, &scn, 2000);
  }
  ~Scene() {
    mjv_freeScene(&scn);
    mj_deleteData(d);
    mj_deleteModel(m);
  }
};

TEST(CursorRay, AgreesWithMujocoPickingOnEveryCamera) {
  Scene s;
  ASSERT_NE(s.m, nullptr);
  const double aspect = 640.0 / 480.0;
  int hits = 0;
  for (const std::string& name : sceneCameraNames(s.m)) {
    mjvCamera cam = sceneCamera(s.m, name);
    mjv_updateScene(s.m, s.d, &s.vopt, nullptr, &cam, mjCAT_ALL, &s.scn);
    for (double x : {0.2, 0.5, 0.8})
      for (double y : {0.25, 0.5, 0.7}) {
        mjtNum p[3];
        int geom = -1, skin = -1;
        if (mjv_select(s.m, s.d, &s.vopt, aspect, x, y, &s.scn, p, &geom, &skin) < 0) continue;
        ++hits;
        const Vec3 hit(p[0], p[1], p[2]);
        const Ray r = cursorRay(s.scn, aspect, x, y);
        const Vec3 off = (hit - r.origin) - (hit - r.origin).dot(r.dir) * r.dir;
        EXPECT_LT(off.norm(), 1e-4 * (hit - r.origin).norm()) << name << " at " << x << ", " << y;
        EXPECT_GT((hit - r.origin).dot(r.dir), 0.0);
        double px = -1, py = -1;
        ASSERT_TRUE(projectPoint(s.scn, aspect, hit, &px, &py));
        EXPECT_NEAR(px, x, 1e-4) << name;
        EXPECT_NEAR(py, y, 1e-4) << name;
      }
  }
  EXPECT_GT(hits, 10);  // the check ran on real picks
}

TEST(CursorRay, PlaneHitLiesOnPlaneAndRay) {
  Ray r;
  r.origin = Vec3(1, 2, 3);
  r.dir = Vec3(0.3, -0.2, -1).normalized();
  Vec3 hit;
  ASSERT_TRUE(hitPlane(r, Vec3(0, 0, 1), Vec3::UnitZ(), &hit));
  EXPECT_NEAR(hit.z(), 1.0, 1e-12);
  EXPECT_NEAR(((hit - r.origin).normalized() - r.dir).norm(), 0.0, 1e-12);
  EXPECT_FALSE(hitPlane(r, Vec3(0, 0, 5), Vec3::UnitZ(), &hit));  // behind the eye
  r.dir = Vec3::UnitX();
  EXPECT_FALSE(hitPlane(r, Vec3(0, 0, 1), Vec3::UnitZ(), &hit));  // parallel
}

TEST(HandSpring, PullsTowardTheCursorDampsTheGripAndIsCapped) {
  HandSpring s;
  const Vec3 grip(1, 0, 1);
  const Vec3 f = handSpringForce(s, grip + Vec3(0, 0.05, 0), grip, Vec3::Zero());
  EXPECT_NEAR(f.y(), s.stiffness_N_per_m * 0.05, 1e-12);
  EXPECT_NEAR(f.x(), 0.0, 1e-12);
  const Vec3 damped = handSpringForce(s, grip, grip, Vec3(0.5, 0, 0));
  EXPECT_NEAR(damped.x(), -s.damping_Ns_per_m * 0.5, 1e-12);
  const Vec3 far = handSpringForce(s, grip + Vec3(3, 4, 0), grip, Vec3::Zero());
  EXPECT_NEAR(far.norm(), s.force_cap_N, 1e-9);
  EXPECT_NEAR(far.normalized().dot(Vec3(0.6, 0.8, 0)), 1.0, 1e-12);  // capped along the pull
}

}  // namespace
}  // namespace mocaman
