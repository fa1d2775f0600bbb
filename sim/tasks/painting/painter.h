// Painter: spray deposition and the painting metrics. While the spray is on, a ray is cast from
// the nozzle along its axis every control tick; a hit on the wall within range deposits paint
// (spot radius from distance and the spray cone). Paths come from the model's sites
// "<path>_<k>" (a polyline on the wall face). Per path: coverage (fraction of its length with a
// deposit centre within the tolerance), mean/max deviation of the deposits that belong to it,
// completed passes (end-to-end sweeps of the paint point); overspray: deposits farther than
// overspray_m from every path.
#pragma once
#include <mujoco/mujoco.h>

#include <map>
#include <string>
#include <vector>

#include "controller/eigen_types.h"
#include "sim/tasks/task.h"

namespace mocaman {

struct PaintConfig {
  double range_m = 0.6;
  double cone_half_angle_deg = 6.0;
  double tolerance_m = 0.02;
  double overspray_m = 0.05;
  double bin_m = 0.002;            // path discretisation for coverage
  double deposit_period_s = 0.02;  // how often a deposit is kept for rendering
};

using PaintPath = SurfacePath;

struct PathMetrics {
  double coverage = 0.0;
  double mean_deviation_m = 0.0;
  double max_deviation_m = 0.0;
  int passes = 0;
  long deposits = 0;
};

using PaintDeposit = SurfaceSpot;  // group: index of the nearest path, -1 for overspray
using PaintHit = ToolHit;

class Painter {
 public:
  // d: data after mj_forward (for the static wall's pose).
  Painter(const mjModel* m, const mjData* d, const PaintConfig& config, int wall_geom);

  void update(double t, const mjModel* m, const mjData* d, const Vec3& nozzle_p, const Vec3& nozzle_dir, bool spray_on);

  const std::vector<PaintPath>& paths() const { return paths_; }
  int pathIndex(const std::string& name) const;            // -1 if unknown
  const Vec3& wallNormal() const { return wall_normal_; }  // out of the wall, toward the room
  const PaintHit& lastHit() const { return hit_; }
  const std::vector<PaintDeposit>& deposits() const { return deposits_; }
  PathMetrics metrics(int path) const;
  double oversprayFraction() const { return total_hits_ ? double(overspray_hits_) / double(total_hits_) : 0.0; }
  long totalHits() const { return total_hits_; }

 private:
  struct PathState {
    std::vector<char> covered;
    double dev_sum = 0.0, dev_max = 0.0;
    long hits = 0;
    int passes = 0;
    int last_end = 0;  // -1 start, +1 end, 0 none
  };
  PaintConfig cfg_;
  int wall_geom_;
  Vec3 wall_normal_ = Vec3(-1, 0, 0);
  std::vector<PaintPath> paths_;
  std::vector<PathState> state_;
  std::vector<PaintDeposit> deposits_;
  PaintHit hit_;
  double next_deposit_t_ = 0.0;
  long total_hits_ = 0, overspray_hits_ = 0;
};

}  // namespace mocaman
