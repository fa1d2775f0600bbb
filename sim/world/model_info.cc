#include "sim/world/model_info.h"

#include <iomanip>

namespace mocaman {
namespace {

const char* name(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "(unnamed)";
}

const char* jointType(int t) {
  switch (t) {
    case mjJNT_FREE: return "free";
    case mjJNT_BALL: return "ball";
    case mjJNT_SLIDE: return "slide";
    default: return "hinge";
  }
}

}  // namespace

void printModelInfo(const mjModel* m, std::ostream& out) {
  out << std::fixed << std::setprecision(4);
  out << "model: nq " << m->nq << ", nv " << m->nv << ", nu " << m->nu << ", nbody " << m->nbody << ", timestep "
      << m->opt.timestep << " s\n";
  out << "joints (" << m->njnt << "):\n";
  for (int j = 0; j < m->njnt; ++j) {
    out << "  " << std::left << std::setw(16) << name(m, mjOBJ_JOINT, j) << std::right << " "
        << jointType(m->jnt_type[j]);
    if (m->jnt_limited[j]) out << "  range [" << m->jnt_range[2 * j] << ", " << m->jnt_range[2 * j + 1] << "]";
    out << "\n";
  }
  out << "actuators (" << m->nu << "):\n";
  for (int a = 0; a < m->nu; ++a) {
    out << "  " << std::left << std::setw(16) << name(m, mjOBJ_ACTUATOR, a) << std::right;
    if (m->actuator_ctrllimited[a])
      out << " ctrl [" << m->actuator_ctrlrange[2 * a] << ", " << m->actuator_ctrlrange[2 * a + 1] << "]";
    if (m->actuator_forcelimited[a])
      out << " force [" << m->actuator_forcerange[2 * a] << ", " << m->actuator_forcerange[2 * a + 1] << "]";
    out << "\n";
  }
  out << "sensors (" << m->nsensor << "):\n";
  for (int s = 0; s < m->nsensor; ++s)
    out << "  " << std::left << std::setw(16) << name(m, mjOBJ_SENSOR, s) << std::right << " dim " << m->sensor_dim[s]
        << "\n";
  double total = 0.0;
  out << "bodies (mass kg):\n";
  for (int b = 1; b < m->nbody; ++b) {
    out << "  " << std::left << std::setw(16) << name(m, mjOBJ_BODY, b) << std::right << " " << m->body_mass[b] << "\n";
    total += m->body_mass[b];
  }
  out << "total mass: " << total << " kg\n";
  out << "cameras (" << m->ncam << "):";
  for (int c = 0; c < m->ncam; ++c) out << " " << name(m, mjOBJ_CAMERA, c);
  out << "\n";
}

}  // namespace mocaman
