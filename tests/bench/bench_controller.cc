// Google Benchmark of the controller kernels and of one full 1 kHz tick.
// Run: ./build/tests/bench/bench_controller  (figures go into the README's Performance section)
#include <benchmark/benchmark.h>

#include "controller/admittance.h"
#include "controller/whole_body_impedance.h"
#include "controller/wrench_estimator.h"
#include "tests/support/controller_rig.h"

namespace mocaman {
namespace {

// A whole-body configuration around the painting start pose.
Vec10 benchConfiguration(const test::ControllerRig& rig) {
  Vec10 q;
  q << 0.1, 0.2, 0.3, rig.state.q_rad;
  return q;
}

void BM_ControllerUpdate(benchmark::State& st) {
  test::ControllerRig rig;
  rig.press(1);
  rig.human_force_world = Vec3(10, -5, 2);
  for (auto _ : st) rig.step();
}
BENCHMARK(BM_ControllerUpdate);

// The same tick with a stabiliser watching the port (what the population runs use).
void BM_ControllerUpdateVariableDamping(benchmark::State& st) {
  test::ControllerRig rig;
  rig.cfg.stabilizer.kind = StabilizerKind::kVariableDamping;
  rig.init();
  rig.press(1);
  rig.human_force_world = Vec3(10, -5, 2);
  for (auto _ : st) rig.step();
}
BENCHMARK(BM_ControllerUpdateVariableDamping);

void BM_RobotModelKinematics(benchmark::State& st) {
  test::ControllerRig rig;
  Vec10 q = benchConfiguration(rig);
  Mat6x10 J;
  for (auto _ : st) {
    q(3) += 1e-6;  // a new configuration every call: no cached frames
    benchmark::DoNotOptimize(rig.ctrl->model().framePose(Frame::kTcp, q));
    rig.ctrl->model().tcpJacobian(q, J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_RobotModelKinematics);

void BM_RobotModelDynamics(benchmark::State& st) {
  test::ControllerRig rig;
  Mat7 M;
  Vec7 g, c, qd = Vec7::Constant(0.3), q = rig.state.q_rad;
  for (auto _ : st) {
    q(0) += 1e-6;
    rig.ctrl->model().armDynamics(q, qd, 1.0, M, g, c);
    benchmark::DoNotOptimize(c.data());
  }
}
BENCHMARK(BM_RobotModelDynamics);

void BM_WholeBodyLaw(benchmark::State& st) {
  test::ControllerRig rig;
  Vec10 q = benchConfiguration(rig);
  Mat6x10 J;
  rig.ctrl->model().tcpJacobian(q, J);
  Mat7 M;
  rig.ctrl->model().armMass(rig.state.q_rad, 0.0, M);
  const Vec6 F = Vec6::Constant(3.0);
  const Vec10 tau0 = Vec10::Constant(0.5);
  for (auto _ : st)
    benchmark::DoNotOptimize(weightedWholeBodyTorques(J, rig.cfg.base.inertia.cwiseInverse(), M,
                                                      WholeBodyWeights::paper(5.0, 1.0), F, tau0));
}
BENCHMARK(BM_WholeBodyLaw);

void BM_AdmittanceStep(benchmark::State& st) {
  Admittance adm;
  adm.reset(Pose{});
  AdmittanceGains g;
  g.inertia.setConstant(5);
  g.damping.setConstant(70);
  const Vec6 f = Vec6::Constant(1.0);
  for (auto _ : st) {
    adm.step(f, g, 1e-3);
    benchmark::DoNotOptimize(adm.pose());
  }
}
BENCHMARK(BM_AdmittanceStep);

void BM_WrenchEstimator(benchmark::State& st) {
  WrenchEstimator est{WrenchEstimatorConfig{}};
  Pose sensor;
  FtSample s;
  double t = 0;
  for (auto _ : st) {
    s.stamp_s = t;
    benchmark::DoNotOptimize(est.update(t, s, sensor, Vec3::Zero(), 1e-3));
    t += 1e-3;
  }
}
BENCHMARK(BM_WrenchEstimator);

}  // namespace
}  // namespace mocaman

BENCHMARK_MAIN();
