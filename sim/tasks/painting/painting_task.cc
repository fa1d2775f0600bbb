#include "sim/tasks/painting/painting_task.h"

#include "sim/world/mj_handles.h"
#include "sim/world/world.h"

namespace mocaman {

PaintingTask::PaintingTask(const mjModel* m, const mjData* d, const PaintConfig& config)
    : site_nozzle_(mjIdOrThrow(m, mjOBJ_SITE, "nozzle")), painter_(m, d, config, mjIdOrThrow(m, mjOBJ_GEOM, "wall")) {}

Pose PaintingTask::toolFrame(const World& world) const { return world.sitePose(site_nozzle_); }

void PaintingTask::update(double t, const World& world, bool tool_on) {
  const Pose nozzle = toolFrame(world);  // the spray leaves along the nozzle's z axis
  painter_.update(t, world.model(), world.data(), nozzle.p, nozzle.q * Vec3::UnitZ(), tool_on);
}

void PaintingTask::metrics(std::vector<std::pair<std::string, double>>& out) const {
  out.emplace_back("paint.overspray_fraction", painter_.oversprayFraction());
  out.emplace_back("paint.hits", static_cast<double>(painter_.totalHits()));
  for (size_t i = 0; i < painter_.paths().size(); ++i) {
    const PathMetrics pm = painter_.metrics(static_cast<int>(i));
    const std::string p = "paint." + painter_.paths()[i].name + ".";
    out.emplace_back(p + "coverage", pm.coverage);
    out.emplace_back(p + "mean_deviation_m", pm.mean_deviation_m);
    out.emplace_back(p + "max_deviation_m", pm.max_deviation_m);
    out.emplace_back(p + "passes", pm.passes);
  }
}

std::vector<std::string> PaintingTask::columns() const {
  return {"paint_valid", "paint_x_m", "paint_y_m", "paint_z_m"};
}

void PaintingTask::columnValues(std::vector<double>& out) const {
  const ToolHit& hit = painter_.lastHit();
  const Vec3 p = hit.valid ? hit.p : Vec3::Zero();
  out.push_back(hit.valid);
  out.push_back(p.x());
  out.push_back(p.y());
  out.push_back(p.z());
}

const SurfacePath* PaintingTask::path(const std::string& name) const {
  const int i = painter_.pathIndex(name);
  return i < 0 ? nullptr : &painter_.paths()[static_cast<size_t>(i)];
}

}  // namespace mocaman
