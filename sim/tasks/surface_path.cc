#include <algorithm>
#include <cmath>

#include "sim/tasks/task.h"

namespace mocaman {

void SurfacePath::project(const Vec3& p, double* distance, double* arc) const {
  double best = 1e300, best_arc = 0.0;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec3 a = points[i], ab = points[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double dist = (a + u * ab - p).norm();
    if (dist < best) {
      best = dist;
      best_arc = cumulative[i] + u * std::sqrt(len2);
    }
  }
  *distance = best;
  *arc = best_arc;
}

Vec3 SurfacePath::at(double arc) const {
  arc = std::clamp(arc, 0.0, length);
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    if (arc <= cumulative[i + 1] || i + 2 == points.size()) {
      const double seg = cumulative[i + 1] - cumulative[i];
      const double u = seg > 0 ? (arc - cumulative[i]) / seg : 0.0;
      return points[i] + u * (points[i + 1] - points[i]);
    }
  }
  return points.back();
}

}  // namespace mocaman
