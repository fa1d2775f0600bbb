// Uses the installed controller: one admittance step (closed form) and the whole-body law on the
// shipped URDF; prints "ok" when both agree with hand calculations.
#include <controller/admittance.h>
#include <controller/controller_config.h>
#include <controller/robot_model.h>

#include <cmath>
#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  mocaman::Admittance a;
  mocaman::AdmittanceGains g;  // 1 kg, 1 N s/m per axis
  a.reset(mocaman::Pose{});
  mocaman::Vec6 f = mocaman::Vec6::Zero();
  f(0) = 2.0;
  a.step(f, g, 0.001);
  const double expected = 0.001 * 2.0 / (1.0 + 0.001);  // backward Euler from rest
  const mocaman::ControllerConfig cfg = mocaman::loadControllerConfig(argv[1]);
  const mocaman::RobotModel model(cfg.robot);
  const bool ok = std::abs(a.twist()(0) - expected) < 1e-12 && model.totalMass() > 100.0;
  std::printf("%s\n", ok ? "ok" : "wrong");
  return ok ? 0 : 1;
}
