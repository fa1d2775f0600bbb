// The robot's collision filter: every excluded body pair either cannot pass MuJoCo's own filter
// (bitmasks, parent bodies, no geoms) or is kept apart by the joint limits, which is shown by
// sampling the arm's configuration space within its limits and descending from the closest
// samples; the all-pairs copy really tests what the model excludes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>

#include "sim/world/contact_filter.h"
#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

constexpr double kClearance_m = 0.01;  // an excluded pair must stay this far apart (geom margins are 0)
constexpr double kProbe_m = 0.1;       // distances are reported up to this

// The scene's robot with every robot geom colliding with every other (the world's off), each
// contact reported out to kProbe_m, and no excludes: mj_collision then lists the distance of each
// robot geom pair closer than kProbe_m.
struct Prober {
  MjModelPtr m;
  MjDataPtr d;
  std::vector<int> joints;  // the robot's limited joints (arm and fingers)
  explicit Prober(const mjModel* scene) : m(withAllPairs(scene)) {
    const int base = mj_name2id(m.get(), mjOBJ_BODY, "base_link");
    for (int g = 0; g < m->ngeom; ++g) {
      const bool collides = m->geom_contype[g] || m->geom_conaffinity[g];
      const bool robot = onRobot(m->geom_bodyid[g], base);
      m->geom_contype[g] = m->geom_conaffinity[g] = (robot && collides) ? 4 : 0;
      m->geom_margin[g] = kProbe_m;
    }
    for (int j = 0; j < m->njnt; ++j)
      if (m->jnt_limited[j] && onRobot(m->jnt_bodyid[j], base)) joints.push_back(j);
    m->nconmax = 2000;
    d.reset(mj_makeData(m.get()));
  }
  bool onRobot(int b, int base) const {
    while (b > 0 && b != base) b = m->body_parentid[b];
    return b == base;
  }
  // The distance of bodies (b1, b2) at joint values q (one per `joints`), kProbe_m when farther.
  double distance(const std::vector<double>& q, int b1, int b2) {
    for (size_t k = 0; k < joints.size(); ++k) d->qpos[m->jnt_qposadr[joints[k]]] = q[k];
    mj_kinematics(m.get(), d.get());
    mj_collision(m.get(), d.get());
    double best = kProbe_m;
    for (int c = 0; c < d->ncon; ++c) {
      const int c1 = m->geom_bodyid[d->contact[c].geom1], c2 = m->geom_bodyid[d->contact[c].geom2];
      if ((c1 == b1 && c2 == b2) || (c1 == b2 && c2 == b1)) best = std::min(best, d->contact[c].dist);
    }
    return best;
  }
  double lo(size_t k) const { return m->jnt_range[2 * joints[k]]; }
  double hi(size_t k) const { return m->jnt_range[2 * joints[k] + 1]; }
};

// Coordinate descent from q within the joint limits, halving the step: a local minimum of the pair's distance.
double descend(Prober& p, std::vector<double> q, int b1, int b2) {
  double best = p.distance(q, b1, b2);
  for (double step = 0.2; step > 1e-3; step /= 2) {
    for (bool improved = true; improved;) {
      improved = false;
      for (size_t k = 0; k < q.size(); ++k)
        for (double dir : {-1.0, 1.0}) {
          std::vector<double> t = q;
          t[k] = std::clamp(q[k] + dir * step, p.lo(k), p.hi(k));
          const double dist = p.distance(t, b1, b2);
          if (dist < best) best = dist, q = t, improved = true;
        }
    }
  }
  return best;
}

TEST(ContactFilter, EveryExcludedPairIsFilteredAnywayOrKeptApartByTheJointLimits) {
  const MjModelPtr scene = loadMjModel(test::scenePath());
  std::vector<std::pair<int, int>> geometric;
  for (const auto& [b1, b2] : excludedBodyPairs(scene.get()))
    if (!filteredAnyway(scene.get(), b1, b2)) geometric.emplace_back(b1, b2);
  ASSERT_FALSE(geometric.empty());  // else this test would prove nothing

  Prober p(scene.get());
  ASSERT_EQ(p.joints.size(), 9u);  // 7 arm joints, 2 fingers
  std::mt19937_64 rng(7);
  std::map<std::pair<int, int>, std::pair<double, std::vector<double>>> closest;
  for (int s = 0; s < 10000; ++s) {
    std::vector<double> q(p.joints.size());
    for (size_t k = 0; k < q.size(); ++k) q[k] = std::uniform_real_distribution<double>(p.lo(k), p.hi(k))(rng);
    for (const auto& pair : geometric) {
      const double dist = p.distance(q, pair.first, pair.second);
      auto it = closest.find(pair);
      if (it == closest.end() || dist < it->second.first) closest[pair] = {dist, q};
    }
  }
  for (const auto& pair : geometric) {
    const char* n1 = mj_id2name(scene.get(), mjOBJ_BODY, pair.first);
    const char* n2 = mj_id2name(scene.get(), mjOBJ_BODY, pair.second);
    const auto& [sampled, q] = closest[pair];
    const double local = descend(p, q, pair.first, pair.second);
    std::printf("%s - %s: closest sampled %.4f m, after descent %.4f m\n", n1, n2, sampled, local);
    EXPECT_GT(local, kClearance_m) << n1 << " - " << n2 << " can come within the clearance: do not exclude it";
  }
}

// Two overlapping boxes on two bodies, excluded: no contact; the all-pairs copy finds it.
TEST(ContactFilter, TheAllPairsCopyTestsWhatTheModelExcludes) {
  const MjModelPtr m = loadMjModelFromString(
      "<mujoco><worldbody><body name='a'><freejoint/><geom type='box' size='.1 .1 .1'/></body>"
      "<body name='b' pos='0.15 0 0'><freejoint/><geom type='box' size='.1 .1 .1'/></body></worldbody>"
      "<contact><exclude body1='a' body2='b'/></contact></mujoco>",
      "two boxes");
  ASSERT_EQ(excludedBodyPairs(m.get()), (std::vector<std::pair<int, int>>{{1, 2}}));
  EXPECT_FALSE(filteredAnyway(m.get(), 1, 2));
  MjDataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  EXPECT_EQ(d->ncon, 0);
  const MjModelPtr all = withAllPairs(m.get());
  MjDataPtr da(mj_makeData(all.get()));
  mj_forward(all.get(), da.get());
  EXPECT_GT(da->ncon, 0);
  const MjModelPtr copy(mj_copyModel(nullptr, all.get()));  // runs copy their model: the copy keeps it
  mj_forward(copy.get(), da.get());
  EXPECT_GT(da->ncon, 0);
}

// The filter's own classification against MuJoCo: a pair it calls filtered anyway yields no
// contact even when overlapping and not excluded.
TEST(ContactFilter, PairsFilteredAnywayMakeNoContactWhenOverlapping) {
  const MjModelPtr m = loadMjModelFromString(
      "<mujoco><worldbody><body name='a'><freejoint/><geom type='box' size='.1 .1 .1' contype='4' conaffinity='1'/>"
      "<body name='c' pos='-0.1 0 0'><joint type='hinge'/><geom type='box' size='.1 .1 .1'/></body></body>"
      "<body name='b' pos='-0.15 0 0'><freejoint/><geom type='box' size='.1 .1 .1' contype='4' conaffinity='1'/>"
      "</body></worldbody></mujoco>",
      "three boxes");
  EXPECT_TRUE(filteredAnyway(m.get(), 1, 3));   // a - b: bitmasks 4/1 against 4/1
  EXPECT_TRUE(filteredAnyway(m.get(), 1, 2));   // a - c: parent and child
  EXPECT_FALSE(filteredAnyway(m.get(), 2, 3));  // c - b: 1/1 against 4/1
  MjDataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  EXPECT_GT(d->ncon, 0);  // all three overlap: only c - b may touch
  for (int c = 0; c < d->ncon; ++c) {
    const int b1 = m->geom_bodyid[d->contact[c].geom1], b2 = m->geom_bodyid[d->contact[c].geom2];
    EXPECT_FALSE(filteredAnyway(m.get(), b1, b2)) << b1 << " - " << b2;
  }
}

}  // namespace
}  // namespace mocaman
