// The shipped MJCF and URDF load, and their masses are the published ones (docs/modelling.md).
#include <gtest/gtest.h>

#include <map>

#include "controller/robot_model.h"
#include "sim/world/mj_handles.h"
#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

// franka_ros inertial.yaml (Gaz et al.) and the SUMMIT-XL STEEL URDF (docs/modelling.md). The end-effector
// parts are this project's documented choices (moca.xml header).
const std::map<std::string, double> kPublishedMassKg = {
    {"base_link", 125.0},      {"wheel_fl", 6.5},         {"wheel_fr", 6.5},         {"wheel_rl", 6.5},
    {"wheel_rr", 6.5},         {"panda_link0", 0.629769}, {"panda_link1", 4.970684}, {"panda_link2", 0.646926},
    {"panda_link3", 3.228604}, {"panda_link4", 3.587895}, {"panda_link5", 1.225946}, {"panda_link6", 1.666555},
    {"panda_link7", 0.735522}, {"ee_adapter", 0.1},       {"gripper", 0.48},         {"finger_left", 0.01},
    {"finger_right", 0.01},    {"ft_sensor_body", 0.3},
};

TEST(Models, SceneLoadsWithTheNamedPartsTheSimulationNeeds) {
  MjModelPtr m = loadMjModel(test::scenePath());
  for (const char* site : {"tcp", "ft_sensor", "handle_grip", "nozzle", "path1_0", "path1_1", "path2_0", "path2_1",
                           "floor_start", "floor_target"})
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, site), 0) << site;
  for (const char* cam : {"overview", "side", "follow"}) EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, cam), 0) << cam;
  for (const char* geom : {"button1", "button2", "button3", "button4", "wall"})
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, geom), 0) << geom;
  EXPECT_GE(m->vis.global.offwidth, 1280);
  EXPECT_GE(m->vis.global.offheight, 720);
  EXPECT_DOUBLE_EQ(m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, "sprayer")], 1.5);
  EXPECT_EQ(m->eq_active[mj_name2id(m.get(), mjOBJ_EQUALITY, "grasp")], 0);
}

TEST(Models, RobotMjcfIsIncludableAndHasTheDocumentedActuators) {
  // moca.xml is a <mujocoinclude>; the scene compiles it. Its actuators carry the Panda limits.
  MjModelPtr m = loadMjModel(test::scenePath());
  const double limits[7] = {87, 87, 87, 87, 12, 12, 12};
  for (int i = 0; i < 7; ++i) {
    const int a = mj_name2id(m.get(), mjOBJ_ACTUATOR, ("panda_tau" + std::to_string(i + 1)).c_str());
    ASSERT_GE(a, 0);
    EXPECT_EQ(m->actuator_gaintype[a], mjGAIN_FIXED);
    EXPECT_EQ(m->actuator_biastype[a], mjBIAS_NONE);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], limits[i]);
  }
  const int vx = mj_name2id(m.get(), mjOBJ_ACTUATOR, "base_vx");
  EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * vx + 1], 1.5);
}

TEST(Models, MjcfMassesArePublishedValues) {
  MjModelPtr m = loadMjModel(test::scenePath());
  for (const auto& [body, mass] : kPublishedMassKg) {
    const int id = mj_name2id(m.get(), mjOBJ_BODY, body.c_str());
    ASSERT_GE(id, 0) << body;
    EXPECT_NEAR(m->body_mass[id], mass, 1e-12) << body;
  }
}

TEST(Models, UrdfParsesAndItsMassesArePublishedValues) {
  RobotModelConfig cfg;
  cfg.urdf_path = test::urdfPath();
  RobotModel model(cfg);
  double sum = 0.0;
  for (const auto& [link, mass] : kPublishedMassKg) {
    EXPECT_NEAR(model.linkMass(link), mass, 1e-12) << link;
    sum += mass;
  }
  // handle_link (0.2 kg) completes the robot.
  EXPECT_NEAR(model.totalMass(), sum + 0.2, 1e-9);
}

TEST(Models, RobotTotalMassAgreesBetweenMjcfAndUrdf) {
  MjModelPtr m = loadMjModel(test::scenePath());
  const int base = mj_name2id(m.get(), mjOBJ_BODY, "base_link");
  RobotModelConfig cfg;
  cfg.urdf_path = test::urdfPath();
  RobotModel model(cfg);
  EXPECT_NEAR(m->body_subtreemass[base], model.totalMass(), 1e-9);
}

}  // namespace
}  // namespace mocaman
