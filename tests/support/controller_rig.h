// A controller driven open loop (no physics): the robot stays at a fixed state, the F/T sensor
// reads the handle's weight plus an optional human wrench, buttons come from a real ButtonBoard.
#pragma once
#include <memory>

#include "controller/button_board.h"
#include "controller/moca_man_controller.h"
#include "tests/support/test_paths.h"

namespace mocaman::test {

struct ControllerRig {
  ControllerConfig cfg = loadControllerConfig(src("scenarios/gains/default.yaml"));
  std::unique_ptr<MocaManController> ctrl;
  std::unique_ptr<ButtonBoard> board;
  RobotState state;
  FtSample ft;
  Vec3 human_force_world = Vec3::Zero();
  bool force_at_grip = false;  // the human's force acts at the handle's grip point, else at the sensor
  int tick = 0;
  std::array<bool, 4> pins{};
  Command cmd;

  ControllerRig() { init(); }
  void init() {
    ctrl = std::make_unique<MocaManController>(cfg);
    board = std::make_unique<ButtonBoard>(cfg.buttons);
    state.q_rad << 0.278, -0.075, 0.435, -1.859, -0.643, 2.318, 1.826;  // the painting start pose
  }
  double time() const { return tick * 1e-3; }
  // The raw sensor reading for the handle weight plus the human force at the sensor origin.
  Vec6 sensorReading() const {
    Vec10 q;
    q << state.base_pose, state.q_rad;
    const Pose s = ctrl->model().framePose(Frame::kFtSensor, q);
    const Vec3 f_world = human_force_world + Vec3(0, 0, -9.81 * cfg.wrench.handle_mass_kg);
    Vec6 w;
    w.head<3>() = s.q.conjugate() * f_world;
    w.tail<3>() = cfg.wrench.handle_com_m.cross(s.q.conjugate() * Vec3(0, 0, -9.81 * cfg.wrench.handle_mass_kg));
    if (force_at_grip) {
      const Vec3 lever = ctrl->model().framePose(Frame::kHandle, q).p - s.p;
      w.tail<3>() += s.q.conjugate() * lever.cross(human_force_world);
    }
    return w;
  }
  void step() {
    const double t = time();
    state.time_s = t;
    state.base_stamp_s = t;  // fresh odometry: the base stands still
    ft.wrench = sensorReading();
    ft.stamp_s = t;
    ButtonMsg msg;
    const bool have = tick % 5 == 0 && board->sample(t, pins, &msg);
    cmd = ctrl->update(t, state, ft, have ? &msg : nullptr);
    ++tick;
  }
  void run(int ticks) {
    for (int k = 0; k < ticks; ++k) step();
  }
  void press(int button) {
    pins[button - 1] = true;
    run(100);
    pins[button - 1] = false;
    run(100);
  }
};

}  // namespace mocaman::test
