#include "sim/viewer/cursor_ray.h"

#include <cmath>

namespace mocaman {
namespace {

// The eye's frame and frustum: mjr_render uses the average of the scene's two (stereo) cameras,
// with the frustum's horizontal half-width set from the aspect ratio.
struct Eye {
  Vec3 pos, forward, up, right;
  double near_m, center, bottom, top, half_width;
};

Eye eyeOf(const mjvScene& scn, double aspect) {
  const mjvGLCamera c = mjv_averageCamera(&scn.camera[0], &scn.camera[1]);
  Eye e;
  e.pos = Vec3(c.pos[0], c.pos[1], c.pos[2]);
  e.forward = Vec3(c.forward[0], c.forward[1], c.forward[2]).normalized();
  e.up = Vec3(c.up[0], c.up[1], c.up[2]).normalized();
  e.right = e.forward.cross(e.up);
  e.near_m = c.frustum_near;
  e.center = c.frustum_center;
  e.bottom = c.frustum_bottom;
  e.top = c.frustum_top;
  e.half_width = 0.5 * aspect * (c.frustum_top - c.frustum_bottom);
  return e;
}

}  // namespace

Ray cursorRay(const mjvScene& scn, double aspect, double x01, double y01) {
  const Eye e = eyeOf(scn, aspect);
  const double x = e.center - e.half_width + 2.0 * e.half_width * x01;
  const double y = e.bottom + (e.top - e.bottom) * y01;
  Ray r;
  r.origin = e.pos;
  r.dir = (e.near_m * e.forward + x * e.right + y * e.up).normalized();
  return r;
}

bool projectPoint(const mjvScene& scn, double aspect, const Vec3& p, double* x01, double* y01) {
  const Eye e = eyeOf(scn, aspect);
  const Vec3 v = p - e.pos;
  const double depth = v.dot(e.forward);
  if (depth <= 1e-9) return false;
  const double x = e.near_m * v.dot(e.right) / depth, y = e.near_m * v.dot(e.up) / depth;
  *x01 = (x - (e.center - e.half_width)) / (2.0 * e.half_width);
  *y01 = (y - e.bottom) / (e.top - e.bottom);
  return true;
}

bool hitPlane(const Ray& ray, const Vec3& on_plane, const Vec3& normal, Vec3* hit) {
  const double den = ray.dir.dot(normal);
  if (std::abs(den) < 1e-9) return false;
  const double s = (on_plane - ray.origin).dot(normal) / den;
  if (s <= 0.0) return false;
  *hit = ray.origin + s * ray.dir;
  return true;
}

}  // namespace mocaman
