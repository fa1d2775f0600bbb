// The scene's collisions as predefined pairs (sim/world/contact_pairs.h) give the contacts of the
// dynamic path: in random robot configurations all over the painting cell (the base against the
// wall and the stand, the arm folded onto itself and the base, the grasped sprayer), mj_collision
// of the predefined model lists the same contacts, in the same order, as the model loaded as
// written, byte for byte; and turning a geom's contacts off goes back to the dynamic path.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <filesystem>
#include <random>

#include "sim/world/contact_filter.h"
#include "sim/world/contact_pairs.h"
#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

// A configuration drawn within the joint limits, the base anywhere between the start and the wall.
void drawConfiguration(const mjModel* m, mjData* d, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  mj_resetDataKeyframe(m, d, 0);
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
    double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
    const std::string name = mj_id2name(m, mjOBJ_JOINT, j);
    if (name == "base_x") lo = 0.0, hi = 2.6;
    if (name == "base_y") lo = -0.5, hi = 0.5;
    if (name == "base_yaw") lo = -3.2, hi = 3.2;
    d->qpos[m->jnt_qposadr[j]] = lo + (hi - lo) * unit(rng);
  }
}

// Every field, to the last one (the struct's tail padding is not part of a contact).
bool sameContacts(const mjData* a, const mjData* b) {
  if (a->ncon != b->ncon) return false;
  for (int c = 0; c < a->ncon; ++c)
    if (std::memcmp(a->contact + c, b->contact + c, offsetof(mjContact, efc_address) + sizeof(int)) != 0) return false;
  return true;
}

TEST(ContactPairs, PredefinedPairsListTheDynamicPathsContactsInItsOrder) {
  const std::string scene = test::scenePath();
  const MjModelPtr dynamic = loadMjModel(scene);
  const MjModelPtr pairs = loadSceneModel(scene);
  ASSERT_EQ(pairs->opt.collision, mjCOL_PAIR);
  ASSERT_EQ(static_cast<size_t>(pairs->npair), dynamicGeomPairs(dynamic.get()).size());
  ASSERT_GT(pairs->npair, 0);
  dynamic->nconmax = pairs->nconmax = 1000;
  MjDataPtr dd(mj_makeData(dynamic.get())), dp(mj_makeData(pairs.get()));
  std::mt19937_64 rng(7);
  int contacts = 0, self = 0, world = 0, differ = 0;
  const int base = mj_name2id(dynamic.get(), mjOBJ_BODY, "base_link");
  for (int sample = 0; sample < 3000; ++sample) {
    drawConfiguration(dynamic.get(), dd.get(), rng);
    mju_copy(dp->qpos, dd->qpos, dynamic->nq);
    mj_fwdPosition(dynamic.get(), dd.get());
    mj_fwdPosition(pairs.get(), dp.get());
    differ += !sameContacts(dd.get(), dp.get());
    contacts += dd->ncon;
    for (int c = 0; c < dd->ncon; ++c) {
      const int b1 = dynamic->geom_bodyid[dd->contact[c].geom1], b2 = dynamic->geom_bodyid[dd->contact[c].geom2];
      const bool robot1 = dynamic->body_rootid[b1] == base, robot2 = dynamic->body_rootid[b2] == base;
      self += robot1 && robot2;
      world += (b1 == 0) != (b2 == 0);
    }
  }
  EXPECT_EQ(differ, 0);
  // Contacts of both kinds were compared, not only their absence.
  EXPECT_GT(self, 100);
  EXPECT_GT(world, 100);
  EXPECT_GT(contacts, 1000);
}

TEST(ContactPairs, TurningContactsOffGoesBackToTheDynamicPath) {
  const MjModelPtr m = loadSceneModel(test::scenePath());
  const int sprayer = mj_name2id(m.get(), mjOBJ_BODY, "sprayer");
  ASSERT_GE(sprayer, 0);
  disableGeomContacts(m.get(), [&](int g) { return m->geom_bodyid[g] == sprayer; });
  EXPECT_EQ(m->opt.collision, mjCOL_DYNAMIC);
  for (const auto& [g1, g2] : dynamicGeomPairs(m.get()))
    EXPECT_TRUE(m->geom_bodyid[g1] != sprayer && m->geom_bodyid[g2] != sprayer);
  // At the start the sprayer stands on its stand: with its contacts off, none is left there.
  MjDataPtr d(mj_makeData(m.get()));
  mj_resetDataKeyframe(m.get(), d.get(), 0);
  mj_fwdPosition(m.get(), d.get());
  for (int c = 0; c < d->ncon; ++c) {
    EXPECT_NE(m->geom_bodyid[d->contact[c].geom1], sprayer);
    EXPECT_NE(m->geom_bodyid[d->contact[c].geom2], sprayer);
  }
}

TEST(ContactPairs, ASceneWithoutNamedGeomsOrWithItsOwnPairsStaysDynamic) {
  const std::string dir = ::testing::TempDir() + "/mocaman_contact_pairs";
  std::filesystem::create_directories(dir);
  const std::string own = dir + "/own_pairs.xml";
  std::FILE* f = std::fopen(own.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs(
      "<mujoco><worldbody><geom name='floor' type='plane' size='1 1 0.1'/>"
      "<body pos='0 0 0.1'><freejoint/><geom name='ball' size='0.1'/></body></worldbody>"
      "<contact><pair geom1='floor' geom2='ball'/></contact></mujoco>",
      f);
  std::fclose(f);
  EXPECT_EQ(loadSceneModel(own)->opt.collision, mjCOL_ALL);
  const std::string unnamed = dir + "/unnamed.xml";
  f = std::fopen(unnamed.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs(
      "<mujoco><worldbody><geom type='plane' size='1 1 0.1'/>"
      "<body pos='0 0 0.1'><freejoint/><geom size='0.1'/></body></worldbody></mujoco>",
      f);
  std::fclose(f);
  EXPECT_EQ(loadSceneModel(unnamed)->opt.collision, mjCOL_ALL);
}

}  // namespace
}  // namespace mocaman
