// Planar base frames: body and world twists are each other's inverse, and wrapToPi is std::remainder
// by 2 pi bit for bit, on both sides of every boundary its shortcut tests.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "controller/planar.h"

namespace mocaman {
namespace {

TEST(Planar, BodyAndWorldTwistsAreInverse) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3 body(u(rng), u(rng), u(rng));
    const double yaw = u(rng);
    const Vec3 world = bodyToWorld(body, yaw);
    EXPECT_NEAR(world.head<2>().norm(), body.head<2>().norm(), 1e-12);  // a rotation
    EXPECT_EQ(world(2), body(2));
    EXPECT_LT((worldToBody(world, yaw) - body).norm(), 1e-12);
  }
  EXPECT_LT((bodyToWorld(Vec3(1, 0, 0), M_PI / 2) - Vec3(0, 1, 0)).norm(), 1e-15);
}

TEST(Planar, WrapToPiIsTheRemainderByTwoPiBitForBit) {
  std::vector<double> angles = {0.0, -0.0, 1e-300, -1e-300, M_PI, -M_PI, 2 * M_PI, -2 * M_PI, 3 * M_PI, 1e6, -1e6};
  for (double a : {M_PI, 2 * M_PI, 3 * M_PI})
    for (double s : {1.0, -1.0}) {
      angles.push_back(s * std::nextafter(a, 0.0));
      angles.push_back(s * std::nextafter(a, 10.0));
    }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int i = 0; i < 10000; ++i) angles.push_back(u(rng));
  for (double a : angles) {
    const double w = wrapToPi(a), r = std::remainder(a, 2.0 * M_PI);
    EXPECT_EQ(std::signbit(w), std::signbit(r)) << a;
    EXPECT_EQ(w, r) << a;
    EXPECT_LE(std::abs(w), M_PI) << a;
  }
}

}  // namespace
}  // namespace mocaman
