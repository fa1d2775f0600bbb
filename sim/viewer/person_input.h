// PersonInput: the person at the viewer as the run's external human (sim/human/external_hand.h).
// The window's thread sets what the person does (a drag's cursor point, the keys held); before
// each tick the physics thread turns it into the hand's input (the drag's spring-damper on the
// grip, a twist about the vertical while a key is held, the buttons) for Run::setHandInput, and
// records it for the session's input log. Both threads call it under the physics mutex.
#pragma once
#include <array>

#include "sim/human/external_hand.h"
#include "sim/human/recorded_hand.h"
#include "sim/viewer/hand_spring.h"

namespace mocaman {

struct PersonIntent {
  bool dragging = false;
  Vec3 cursor = Vec3::Zero();  // the drag's 3-D point, world frame
  std::array<bool, 4> buttons{};
  int twist = 0;  // -1, 0, +1: the base turned clockwise, not, counter-clockwise (seen from above)
};

class World;

class PersonInput {
 public:
  explicit PersonInput(const HandSpring& spring, double twist_Nm) : spring_(spring), twist_Nm_(twist_Nm) {}
  ExternalHandInput input(long tick, const World& world);

  PersonIntent& intent() { return intent_; }
  const ExternalHandInput& last() const { return last_; }
  const InputLogWriter& log() const { return log_; }

 private:
  HandSpring spring_;
  double twist_Nm_;
  PersonIntent intent_;
  ExternalHandInput last_;
  InputLogWriter log_;
};

}  // namespace mocaman
