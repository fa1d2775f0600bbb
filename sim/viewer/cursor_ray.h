// The geometry between the window and the world: the ray from the eye through a point of the
// viewport, the inverse (where a world point appears), and the ray's hit on a plane. It reads the
// camera MuJoCo placed in an mjvScene (mjv_updateScene), as the frustum mjr_render draws with.
#pragma once
#include <mujoco/mujoco.h>

#include "controller/eigen_types.h"

namespace mocaman {

struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 dir = Vec3::UnitX();  // unit
};

// Viewport points are fractions: x from the left, y from the bottom, both in [0, 1].
Ray cursorRay(const mjvScene& scn, double aspect, double x01, double y01);
// False for a point behind the eye.
bool projectPoint(const mjvScene& scn, double aspect, const Vec3& p, double* x01, double* y01);
// False when the ray is parallel to the plane or points away from it.
bool hitPlane(const Ray& ray, const Vec3& on_plane, const Vec3& normal, Vec3* hit);

}  // namespace mocaman
