#include "sim/viewer/person_input.h"

#include "sim/world/world.h"

namespace mocaman {

ExternalHandInput PersonInput::input(long tick, const World& world) {
  ExternalHandInput in;
  in.pins = intent_.buttons;
  if (intent_.dragging)
    in.force_N = handSpringForce(spring_, intent_.cursor, world.handleGrip().p, world.handleGripVelocity().head<3>());
  in.moment_Nm = Vec3(0, 0, twist_Nm_ * intent_.twist);
  log_.record(tick, in);
  last_ = in;
  return in;
}

}  // namespace mocaman
