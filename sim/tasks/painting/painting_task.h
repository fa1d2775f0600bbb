// PaintingTask: the paper's task as a Task: the worker sprays the wall's marked paths with the
// sprayer's nozzle (site "nozzle"); the Painter scores them. Wall: geom "wall"; paths: world
// sites "path<k>_<i>" (painter.h).
#pragma once
#include <mujoco/mujoco.h>

#include "sim/tasks/painting/painter.h"
#include "sim/tasks/task.h"

namespace mocaman {

class PaintingTask : public Task {
 public:
  // d: data after mj_forward (the wall is static).
  PaintingTask(const mjModel* m, const mjData* d, const PaintConfig& config);

  void update(double t, const World& world, bool tool_on) override;
  void metrics(std::vector<std::pair<std::string, double>>& out) const override;
  std::vector<std::string> columns() const override;
  void columnValues(std::vector<double>& out) const override;
  const SurfacePath* path(const std::string& name) const override;
  Vec3 surfaceNormal() const override { return painter_.wallNormal(); }
  ToolHit toolHit() const override { return painter_.lastHit(); }
  Pose toolFrame(const World& world) const override;
  const std::vector<SurfaceSpot>& spots() const override { return painter_.deposits(); }

  const Painter& painter() const { return painter_; }

 private:
  int site_nozzle_;
  Painter painter_;
};

}  // namespace mocaman
