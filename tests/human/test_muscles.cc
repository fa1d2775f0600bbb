// The muscle arm: its moment arms (two independent paths, the literature's elbow figures, the
// source model's curves), its strength against the maximum voluntary torques the worker used
// before it, and the static optimisation's bounded QPs against a brute-force reference and each other.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>

#include "sim/human/arm_muscles.h"
#include "sim/human/bounded_qp.h"
#include "sim/human/bounded_qp_low_rank.h"
#include "sim/human/muscle_activations.h"
#include "sim/human/muscle_moment_arms.h"
#include "sim/human/worker_arm.h"
#include "sim/world/mj_handles.h"

namespace mocaman {
namespace {

const std::vector<MomentArmRow>& rows() {
  static const std::vector<MomentArmRow> r = muscleMomentArms(Subject{});  // 1.75 m, 70 kg man
  return r;
}

double momentArm(const std::string& muscle, const std::string& joint, double angle_deg) {
  for (const MomentArmRow& r : rows())
    if (r.muscle == muscle && r.joint == joint && std::abs(r.angle_deg - angle_deg) < 1e-6) return r.moment_arm_m;
  ADD_FAILURE() << muscle << " " << joint << " " << angle_deg << " not found";
  return 0.0;
}

// The figures from Murray, Delp and Buchanan (1995): elbow flexion moment arms at 90 deg.
TEST(MuscleArm, ElbowMomentArmsAt90DegAreInThePublishedRanges) {
  for (const char* m : {"biceps_long", "biceps_short"}) {
    EXPECT_GE(momentArm(m, "elbow_flex", 90), 0.030) << m;
    EXPECT_LE(momentArm(m, "elbow_flex", 90), 0.055) << m;
  }
  EXPECT_GE(momentArm("brachialis", "elbow_flex", 90), 0.012);
  EXPECT_LE(momentArm("brachialis", "elbow_flex", 90), 0.030);
  for (const char* m : {"triceps_long", "triceps_lat", "triceps_med"}) {  // extensors: negative
    EXPECT_LE(momentArm(m, "elbow_flex", 90), -0.012) << m;
    EXPECT_GE(momentArm(m, "elbow_flex", 90), -0.030) << m;
  }
  // The biceps' moment arm peaks near 90 deg (Murray et al. 1995): larger there than extended.
  EXPECT_GT(momentArm("biceps_long", "elbow_flex", 90), 2.0 * momentArm("biceps_long", "elbow_flex", 0));
}

// MuJoCo's actuator moment (its tendon Jacobian) against a central difference of the tendon's
// length: two paths to one number, at every posture model-info prints.
TEST(MuscleArm, ActuatorMomentIsTheTendonLengthsDerivative) {
  int checked = 0;
  double worst = 0.0;
  for (const MomentArmRow& r : rows()) {
    worst = std::max(worst, std::abs(r.moment_arm_m - r.length_fd_moment_arm_m));
    ++checked;
  }
  std::printf("%d moment arms, worst |actuator_moment - dL/dq| %.2e m\n", checked, worst);
  EXPECT_EQ(checked, static_cast<int>(rows().size()));
  EXPECT_GT(checked, kArmMuscles * 4 * 20);
  EXPECT_LT(worst, 1e-5);
}

// Against the source model's own moment arms (MyoSuite's myoArm, computed with MuJoCo: the table
// in tests/human/data), this arm's over its geometric scale. The two share attachment points, not
// kinematics (this arm's shoulder has three hinges where the source has an elevation plane and
// angle; its forearm is turned onto the upper arm's line, removing the carrying angle), so most
// agree to millimetres and a few postures by a wrapping surface's jump (docs/modelling.md).
TEST(MuscleArm, MomentArmsFollowTheSourceModelsCurves) {
  std::ifstream in(std::string(MOCAMAN_SOURCE_DIR) + "/tests/human/data/myoarm_moment_arms.csv");
  ASSERT_TRUE(in.good());
  std::map<std::string, std::string> ours;
  for (const ArmMuscle& m : armMuscles()) ours[m.source] = m.name;
  const ArmSegments arm = winterArm(1.75, 70.0);
  const double scale_upper = arm.upper_arm.length_m / 0.2907;
  std::string line;
  int n = 0, close = 0;
  double worst = 0.0;
  std::string worst_at;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("muscle,", 0) == 0) continue;
    std::stringstream ss(line);
    std::string muscle, joint, angle, value;
    std::getline(ss, muscle, ','), std::getline(ss, joint, ','), std::getline(ss, angle, ','), std::getline(ss, value);
    const double a = std::stod(angle), ref = std::stod(value);
    const double mine = momentArm(ours.at(muscle), joint, a) / scale_upper;
    const double err = std::abs(mine - ref);
    ++n;
    if (err <= std::max(0.005, 0.25 * std::abs(ref))) ++close;
    if (err > worst) worst = err, worst_at = muscle + " " + joint + " " + angle;
  }
  std::printf("%d of %d moment arms within max(5 mm, 25 %%) of myoArm's; worst %.1f mm (%s)\n", close, n, 1e3 * worst,
              worst_at.c_str());
  EXPECT_EQ(n, kArmMuscles * 42);  // per muscle: 15 elbow angles, 9 for each shoulder joint
  EXPECT_GE(close, static_cast<int>(0.95 * n));
}

struct MuscleModel {
  MjModelPtr m;
  MjDataPtr d;
  std::array<int, kArmMuscles> act{};
  int dofs[4] = {0, 1, 2, 3};
  explicit MuscleModel(const Subject& s = {}) {
    const ArmSegments arm = winterArm(s.height_m, s.mass_kg);
    const ArmMuscleXml x = armMuscleXml(arm, Vec3::Zero(), muscleForceScale(s.sex, s.height_m));
    m = loadMjModelFromString(standaloneWorkerModel(arm, Vec3(0, 0, 1.4), 0.0, &x), "the muscle arm");
    d.reset(mj_makeData(m.get()));
    for (int i = 0; i < kArmMuscles; ++i)
      act[static_cast<size_t>(i)] =
          mjIdOrThrow(m.get(), mjOBJ_ACTUATOR, std::string("worker_") + armMuscles()[static_cast<size_t>(i)].name);
  }
  MuscleCapacity at(const Vec4& q) {
    for (int i = 0; i < 4; ++i) d->qpos[i] = q(i), d->qvel[i] = 0.0;
    mj_forward(m.get(), d.get());
    return muscleCapacity(m.get(), d.get(), act, dofs);
  }
};

// All of a joint's agonists at full activation against the maximum voluntary torque the worker's
// strength ceiling used before the muscles (anthropometry.h): not fitted, so within a band. A
// maximal voluntary contraction also co-activates the antagonists, which a model of agonists alone
// omits: its figure should not fall below the measured one.
TEST(MuscleArm, PeakTorquesAreOfTheMaximumVoluntaryTorques) {
  MuscleModel mm;
  auto peak = [&](const Vec4& q, int joint, double sign) {
    const MuscleCapacity c = mm.at(q);
    double t = c.passive_Nm(joint);
    for (int i = 0; i < kArmMuscles; ++i)
      if (sign * c.torque_Nm(joint, i) > 0.0) t += c.torque_Nm(joint, i);
    return std::abs(t);
  };
  const double elbow = peak(Vec4(0, 0, 0, M_PI / 2), 3, 1.0), elbow_ext = peak(Vec4(0, 0, 0, M_PI / 2), 3, -1.0);
  const double shoulder0 = peak(Vec4(0, 0, 0, M_PI / 2), 0, 1.0),
               shoulder45 = peak(Vec4(M_PI / 4, 0, 0, M_PI / 2), 0, 1.0);
  std::printf(
      "1.75 m man, muscles' peaks: elbow flexion %.1f Nm (MVT %.1f), extension %.1f (%.1f); shoulder flexion "
      "at 0 deg %.1f (%.1f), at 45 deg %.1f (%.1f)\n",
      elbow, elbowFlexionMvc_Nm(Sex::kMale), elbow_ext, maxVoluntaryTorque_Nm(Sex::kMale, 3, 0, -1), shoulder0,
      shoulderFlexionMvc_Nm(Sex::kMale, 0), shoulder45, shoulderFlexionMvc_Nm(Sex::kMale, M_PI / 4));
  EXPECT_GT(elbow / elbowFlexionMvc_Nm(Sex::kMale), 0.7);
  EXPECT_LT(elbow / elbowFlexionMvc_Nm(Sex::kMale), 2.0);
  EXPECT_GT(elbow_ext / maxVoluntaryTorque_Nm(Sex::kMale, 3, 0, -1), 0.7);
  EXPECT_LT(elbow_ext / maxVoluntaryTorque_Nm(Sex::kMale, 3, 0, -1), 2.0);
  EXPECT_GT(shoulder45 / shoulderFlexionMvc_Nm(Sex::kMale, M_PI / 4), 0.7);
  EXPECT_LT(shoulder45 / shoulderFlexionMvc_Nm(Sex::kMale, M_PI / 4), 2.0);
  // The source's women-to-men strength ratio carries over: a woman of the same height, half.
  MuscleModel woman(Subject{"w", Sex::kFemale});
  const MuscleCapacity cw = woman.at(Vec4(0, 0, 0, M_PI / 2)), cm = mm.at(Vec4(0, 0, 0, M_PI / 2));
  EXPECT_NEAR(cw.torque_Nm(3, kMuscleBicepsLong) / cm.torque_Nm(3, kMuscleBicepsLong),
              elbowFlexionMvc_Nm(Sex::kFemale) / elbowFlexionMvc_Nm(Sex::kMale), 1e-9);
}

// ---- The bounded QP ----

// The brute-force reference: every assignment of each variable to its lower bound, its upper bound
// or free; the free ones solved from the stationarity equations; the feasible assignment that
// satisfies the KKT sign conditions is the unique minimiser of a strictly convex QP.
QpVector bruteForce(const QpMatrix& H, const QpVector& g, const QpVector& lo, const QpVector& hi) {
  const int n = static_cast<int>(g.size());
  int combos = 1;
  for (int i = 0; i < n; ++i) combos *= 3;
  double best = std::numeric_limits<double>::max();
  QpVector best_x = lo;
  for (int c = 0; c < combos; ++c) {
    QpVector x(n);
    std::vector<int> fr;
    for (int i = 0, k = c; i < n; ++i, k /= 3) {
      if (k % 3 == 0)
        x(i) = lo(i);
      else if (k % 3 == 1)
        x(i) = hi(i);
      else
        fr.push_back(i);
    }
    if (!fr.empty()) {
      Eigen::MatrixXd Hf(fr.size(), fr.size());
      Eigen::VectorXd rhs(fr.size());
      for (size_t a = 0; a < fr.size(); ++a) {
        rhs(a) = -g(fr[a]);
        for (int j = 0; j < n; ++j)
          if (std::find(fr.begin(), fr.end(), j) == fr.end()) rhs(a) -= H(fr[a], j) * x(j);
        for (size_t b = 0; b < fr.size(); ++b) Hf(a, b) = H(fr[a], fr[b]);
      }
      const Eigen::VectorXd xf = Hf.llt().solve(rhs);
      bool feasible = true;
      for (size_t a = 0; a < fr.size(); ++a) {
        x(fr[a]) = xf(a);
        feasible = feasible && xf(a) >= lo(fr[a]) - 1e-12 && xf(a) <= hi(fr[a]) + 1e-12;
      }
      if (!feasible) continue;
    }
    const double f = 0.5 * x.dot(H * x) + g.dot(x);
    if (f < best) best = f, best_x = x;
  }
  return best_x;
}

TEST(BoundedQp, MatchesBruteForceOnRandomProblems) {
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_int_distribution<int> size(1, 8);
  double worst = 0.0;
  int at_bounds = 0;
  for (int k = 0; k < 300; ++k) {
    const int n = size(rng);
    Eigen::MatrixXd A(n + 2, n);
    for (int i = 0; i < A.size(); ++i) A.data()[i] = N(rng);
    QpMatrix H = A.transpose() * A + 1e-3 * Eigen::MatrixXd::Identity(n, n);
    QpVector g(n), lo(n), hi(n), x(n);
    for (int i = 0; i < n; ++i) {
      g(i) = 3.0 * N(rng);
      lo(i) = k % 3 == 0 ? -std::abs(N(rng)) : 0.0;
      hi(i) = lo(i) + 0.2 + std::abs(N(rng));
      x(i) = N(rng);  // warm starts anywhere, in or out of the box
    }
    const QpVector ref = bruteForce(H, g, lo, hi);
    const QpResult r = solveBoxQp(H, g, lo, hi, x);
    EXPECT_TRUE(r.converged) << "problem " << k;
    worst = std::max(worst, (x - ref).cwiseAbs().maxCoeff());
    for (int i = 0; i < n; ++i) at_bounds += ref(i) == lo(i) || ref(i) == hi(i);
  }
  std::printf("300 random box QPs: worst |x - brute force| %.2e, %d variables at bounds\n", worst, at_bounds);
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(at_bounds, 100);  // the bounds were active often: the test exercises them
}

// The low-rank solver (the dual Newton iteration) against the same brute force, through its box-QP
// form with slacks: random rows of mixed scale (up to 300: the arm's weighted rows are 1e3-1e4
// against the activations' 1), some one-sided, warm starts anywhere (mu need not be feasible).
template <int N>
double lowRankAgainstBruteForce(std::mt19937& rng, int& at_bounds, int& one_sided_slack) {
  std::normal_distribution<double> G(0.0, 1.0);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  LowRankQp<N, 3> p;
  for (int k = 0; k < 3; ++k) {
    const double scale = std::pow(10.0, 2.5 * U(rng));
    for (int i = 0; i < N; ++i) p.A(k, i) = scale * G(rng);
    p.b(k) = scale * G(rng);
    p.one_sided[static_cast<size_t>(k)] = k == 2 || (k == 1 && U(rng) < 0.5);
  }
  Eigen::Matrix<double, 3, 1> mu;
  for (int k = 0; k < 3; ++k) mu(k) = U(rng) < 0.3 ? 0.0 : 10.0 * G(rng);
  Eigen::Matrix<double, N, 1> a;
  const LowRankQpResult r = solveLowRankQp(p, mu, a);
  EXPECT_TRUE(r.converged);
  QpMatrix H;
  QpVector g, lo, hi;
  asBoxQp(p, H, g, lo, hi);
  const QpVector ref = bruteForce(H, g, lo, hi);
  for (int i = 0; i < N; ++i) at_bounds += ref(i) == 0.0 || ref(i) == 1.0;
  for (int i = N; i < ref.size(); ++i) one_sided_slack += ref(i) > 0.0;  // a one-sided row in excess
  return (a - ref.head(N)).cwiseAbs().maxCoeff();
}

TEST(BoundedQpLowRank, MatchesBruteForceOnRandomProblems) {
  std::mt19937 rng(13);
  double worst = 0.0;
  int at_bounds = 0, slack = 0;
  for (int k = 0; k < 100; ++k) {
    worst = std::max(worst, lowRankAgainstBruteForce<2>(rng, at_bounds, slack));
    worst = std::max(worst, lowRankAgainstBruteForce<4>(rng, at_bounds, slack));
    worst = std::max(worst, lowRankAgainstBruteForce<5>(rng, at_bounds, slack));
  }
  std::printf("300 low-rank QPs: worst |a - brute force| %.2e, %d activations at bounds, %d rows in excess\n", worst,
              at_bounds, slack);
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(at_bounds, 200);  // both the bounds and the one-sided rows' two sides are exercised
  EXPECT_GT(slack, 30);
}

// The criterion the static optimisation minimises (bounded_qp_low_rank.h's objective).
template <int N, int R>
double lowRankObjective(const LowRankQp<N, R>& p, const Activations& act) {
  Eigen::Matrix<double, N, 1> a;
  for (int i = 0; i < N; ++i) a(i) = act[static_cast<size_t>(i)];
  const Eigen::Matrix<double, R, 1> r = p.A * a - p.b;
  double f = a.squaredNorm();
  for (int k = 0; k < R; ++k) f += p.one_sided[static_cast<size_t>(k)] ? std::pow(std::min(0.0, r(k)), 2) : r(k) * r(k);
  return f;
}

// On the arm's own problems (condition near 1e9), the low-rank solver and the 25-variable box QP
// (bounded_qp.h) make the same torque, and the low-rank solution's criterion is never above the
// box QP's: the box QP stops at a gradient of 1e-12 of the Hessian's largest entry, which in the
// activations' own directions (curvature 2) leaves them up to a few per cent off the minimum.
TEST(StaticOptimisation, TheLowRankSolverMinimisesTheCriterionAtLeastAsWellAsTheBoxQp) {
  MuscleModel mm;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst_torque = 0.0, worst_excess = 0.0;
  int stiffness_binding = 0;
  for (int k = 0; k < 200; ++k) {
    const MuscleCapacity c = mm.at(Vec4(1.2 * u(rng), 0.6 * u(rng) - 0.1, 0.8 * u(rng) - 0.4, 0.6 + 1.4 * u(rng)));
    Eigen::Matrix<double, kArmMuscles, 1> a_true;
    for (int i = 0; i < kArmMuscles; ++i) a_true(i) = 0.4 * u(rng);
    const Vec4 tau = c.torque_Nm * a_true + c.passive_Nm;
    const Vec4 stiff = k % 4 == 0 ? Vec4::Zero() : Vec4(120.0 * u(rng), 120.0 * u(rng), 60.0 * u(rng), 80.0 * u(rng));
    const LowRankQp<kArmMuscles, 8> p = activationQp(c, tau, stiff);
    Eigen::Matrix<double, 8, 1> mu = Eigen::Matrix<double, 8, 1>::Zero();  // a cold start
    Eigen::Matrix<double, kArmMuscles, 1> a;
    ASSERT_TRUE(solveLowRankQp(p, mu, a).converged) << k;
    QpMatrix H;
    QpVector g, lo, hi;
    asBoxQp(p, H, g, lo, hi);
    QpVector x = QpVector::Zero(g.size());
    ASSERT_TRUE(solveBoxQp(H, g, lo, hi, x).converged) << k;
    Activations low_rank, box;
    for (int i = 0; i < kArmMuscles; ++i) low_rank[static_cast<size_t>(i)] = a(i), box[static_cast<size_t>(i)] = x(i);
    const double f_low_rank = lowRankObjective(p, low_rank), f_box = lowRankObjective(p, box);
    EXPECT_LE(f_low_rank, f_box * (1.0 + 1e-12)) << k;
    worst_excess = std::max(worst_excess, f_box / f_low_rank - 1.0);
    const Vec4 t_low_rank = c.torque_Nm * a, t_box = c.torque_Nm * x.head(kArmMuscles);
    worst_torque = std::max(worst_torque, (t_low_rank - t_box).norm() / (tau - c.passive_Nm).norm());
    stiffness_binding += ((c.stiffness_Nm_per_rad * a - stiff).array() < 0.0 && stiff.array() > 0.0).any();
  }
  std::printf("200 arm problems: box QP's criterion up to %.2e above the low-rank solver's, torques within %.2e\n",
              worst_excess, worst_torque);
  EXPECT_LT(worst_torque, 1e-6);
  EXPECT_GT(stiffness_binding, 50);  // the stiffness rows bind in many of them
}

// The static optimisation on the arm: torques the muscles can make are reproduced to 1 %, every
// activation stays in [0, 1]; a torque beyond them saturates its agonists and reports the shortfall.
TEST(StaticOptimisation, ReproducesFeasibleTorquesAndReportsTheShortfall) {
  MuscleModel mm;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ActivationSolution warm;
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Vec4 q(0.6 + 0.6 * u(rng), 0.3 + 0.3 * u(rng), 0.4 * u(rng), 1.2 + 0.6 * u(rng));
    const MuscleCapacity c = mm.at(q);
    // Feasible by construction: the torque of some activations in [0, 0.5].
    Eigen::Matrix<double, kArmMuscles, 1> a_true;
    for (int i = 0; i < kArmMuscles; ++i) a_true(i) = 0.25 * (1.0 + u(rng));
    const Vec4 tau = c.torque_Nm * a_true + c.passive_Nm;
    const ActivationSolution s = solveActivations(c, tau, Vec4::Zero(), warm);
    warm = s;
    EXPECT_TRUE(s.converged);
    for (double a : s.a) EXPECT_TRUE(a >= 0.0 && a <= 1.0);
    worst = std::max(worst, (s.torque_Nm - tau).cwiseAbs().maxCoeff() / std::max(0.1, tau.cwiseAbs().maxCoeff()));
    // The torque MuJoCo itself applies with these activations as ctrl is the one solved for.
    for (int i = 0; i < kArmMuscles; ++i) mm.d->ctrl[mm.act[static_cast<size_t>(i)]] = s.a[static_cast<size_t>(i)];
    mj_fwdActuation(mm.m.get(), mm.d.get());
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(mm.d->qfrc_actuator[j], s.torque_Nm(j), 1e-9 + 1e-9 * std::abs(tau(j)));
  }
  std::printf("200 feasible torques: worst relative error %.2e\n", worst);
  EXPECT_LT(worst, 0.01);
  // 500 Nm of elbow flexion: beyond any arm. The flexors saturate, the shortfall is most of it.
  const MuscleCapacity c = mm.at(Vec4(0.5, 0.2, 0.0, M_PI / 2));
  const ActivationSolution s = solveActivations(c, Vec4(0, 0, 0, 500.0), Vec4::Zero(), ActivationSolution{});
  EXPECT_DOUBLE_EQ(s.a[kMuscleBicepsLong], 1.0);
  EXPECT_DOUBLE_EQ(s.a[armMuscleIndex("brachialis")], 1.0);
  EXPECT_GT(s.torque_shortfall_Nm, 300.0);
}

// A tick asked a non-finite torque (a diverged state upstream) must not poison the ticks after it
// through the warm start: the next finite tick's solution is the cold-started one.
TEST(StaticOptimisation, ANonFiniteTickDoesNotCarryIntoTheNextThroughTheWarmStart) {
  MuscleModel mm;
  const MuscleCapacity c = mm.at(Vec4(0.6, 0.3, 0.1, 1.4));
  const Vec4 tau = c.passive_Nm + Vec4(4.0, 1.0, 0.5, 6.0), stiff(40.0, 30.0, 10.0, 20.0);
  const ActivationSolution cold = solveActivations(c, tau, stiff, ActivationSolution{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ActivationSolution poisoned = solveActivations(c, Vec4(nan, 0.0, 0.0, 0.0), stiff, cold);
  EXPECT_FALSE(poisoned.torque_made);
  const ActivationSolution next = solveActivations(c, tau, stiff, poisoned);
  ASSERT_TRUE(next.torque_made);
  for (int i = 0; i < kArmMuscles; ++i) {
    const double a = next.a[static_cast<size_t>(i)];
    EXPECT_TRUE(a >= 0.0 && a <= 1.0) << i;
    EXPECT_NEAR(a, cold.a[static_cast<size_t>(i)], 1e-9) << i;
  }
}

// A stiffness beyond the muscles (a weak arm asked a stiff hand) must not cost the torque: with
// finite weights one penalised sum would trade newton-metres of torque for stiffness; the solver
// gives the stiffness up instead, keeps as much of it as the torque leaves, and makes the torque.
TEST(StaticOptimisation, TheTorqueComesBeforeTheStiffness) {
  MuscleModel woman(Subject{"w", Sex::kFemale, 1.60, 50.0});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int given_up = 0;
  for (int k = 0; k < 50; ++k) {
    const MuscleCapacity c = woman.at(Vec4(0.8 * u(rng), -0.3 + 0.6 * u(rng), 0.5 * u(rng), 0.5 + 1.5 * u(rng)));
    Eigen::Matrix<double, kArmMuscles, 1> a_true;
    for (int i = 0; i < kArmMuscles; ++i) a_true(i) = 0.6 * u(rng);
    const Vec4 tau = c.torque_Nm * a_true + c.passive_Nm;  // feasible: some activations make it
    const Vec4 stiff = Vec4::Constant(2000.0);             // Nm/rad on every joint: beyond the arm
    const ActivationSolution s = solveActivations(c, tau, stiff, ActivationSolution{});
    const ActivationSolution relaxed = solveActivations(c, tau, Vec4::Zero(), ActivationSolution{});
    for (double a : s.a) ASSERT_TRUE(a >= 0.0 && a <= 1.0);
    EXPECT_TRUE(s.torque_made) << k;
    EXPECT_LT(s.torque_shortfall_Nm, 0.01 * tau.norm() + 1e-3) << k;
    EXPECT_LT(s.stiffness_fraction, 1.0) << k;
    // what it keeps is more than the torque's own activations bring
    EXPECT_GE(s.stiffness_Nm_per_rad.sum(), relaxed.stiffness_Nm_per_rad.sum() * (1.0 - 1e-6) - 1e-6) << k;
    given_up += s.stiffness_fraction < 1.0;
  }
  EXPECT_EQ(given_up, 50);
}

// Squared activations alone leave the antagonists silent; asking the joint stiffness the subject
// renders brings them in (co-contraction), at the same net torque.
TEST(StaticOptimisation, StiffnessComesFromCoContraction) {
  MuscleModel mm;
  const MuscleCapacity c = mm.at(Vec4(0.5, 0.2, 0.0, M_PI / 2));
  const Vec4 tau(4.0, 1.0, 0.0, 3.0);
  const ActivationSolution relaxed = solveActivations(c, tau, Vec4::Zero(), ActivationSolution{});
  // Three times the elbow stiffness the torque alone brings.
  const double target = 3.0 * relaxed.stiffness_Nm_per_rad(3);
  const ActivationSolution stiff = solveActivations(c, tau, Vec4(0, 0, 0, target), ActivationSolution{});
  const double triceps = [](const Activations& a) {
    return a[armMuscleIndex("triceps_lat")] + a[armMuscleIndex("triceps_med")];
  }(relaxed.a);
  EXPECT_LT(triceps, 1e-3);  // a flexion torque: the extensors rest
  EXPECT_GT(stiff.a[armMuscleIndex("triceps_lat")] + stiff.a[armMuscleIndex("triceps_med")], 0.01);
  std::printf("elbow stiffness: %.1f Nm/rad from the torque alone, %.1f asked, %.1f made\n",
              relaxed.stiffness_Nm_per_rad(3), target, stiff.stiffness_Nm_per_rad(3));
  EXPECT_NEAR(stiff.stiffness_Nm_per_rad(3), target, 0.01 * target);
  EXPECT_LT((stiff.torque_Nm - tau).cwiseAbs().maxCoeff(), 0.01 * tau.cwiseAbs().maxCoeff());
  // and the flexors pull harder to hold the net torque against the extensors
  auto flexors = [](const Activations& a) {
    double sum = 0.0;
    for (const char* m : {"biceps_long", "biceps_short", "brachialis", "brachioradialis"}) sum += a[armMuscleIndex(m)];
    return sum;
  };
  EXPECT_GT(flexors(stiff.a), flexors(relaxed.a));
}

// The muscles drive the arm: WorkerArm solves the activations from the state of the last forward
// pass and MuJoCo applies its muscles' force at the next one. Holding the arm forward with the
// sprayer against gravity, stiff (1500 N/m), the torque MuJoCo applies is the one solved for to
// 1 % (the state moved by one step in between), the activations stay in [0, 1], the posture holds,
// and the stiffness the impedance renders is paid by co-contraction (the triceps work although the
// net elbow torque is flexion).
TEST(StaticOptimisation, MusclesDriveTheArmWithTheTorqueSolvedFor) {
  const Subject s;
  const ArmSegments arm = winterArm(s.height_m, s.mass_kg);
  const ArmMuscleXml x = armMuscleXml(arm, Vec3::Zero(), muscleForceScale(s.sex, s.height_m));
  MjModelPtr m = loadMjModelFromString(standaloneWorkerModel(arm, Vec3(0, 0, 1.4), 1.5, &x), "the muscle arm");
  MjDataPtr d(mj_makeData(m.get()));
  MuscleConfig mc;
  mc.endpoint_stiffness_N_per_m = 1500.0;
  WorkerArm w(m.get(), arm, mc);
  ASSERT_TRUE(w.hasMuscles());
  const Vec4 target(0.9, 0.3, 0.1, 1.2);
  for (int i = 0; i < 4; ++i) d->qpos[i] = target(i);
  mj_forward(m.get(), d.get());
  double worst = 0.0, triceps = 0.0;
  for (int k = 0; k < 2000; ++k) {
    w.apply(d.get(), target);
    for (double a : w.muscles().a) ASSERT_TRUE(a >= 0.0 && a <= 1.0);
    const Vec4 solved = w.torques();
    ASSERT_FALSE(w.saturated());
    mj_step(m.get(), d.get());
    Vec4 applied;
    for (int i = 0; i < 4; ++i) applied(i) = d->qfrc_actuator[i];
    worst = std::max(worst, (applied - solved).norm() / solved.norm());
    triceps = std::max(triceps, w.muscles().a[armMuscleIndex("triceps_med")]);
  }
  std::printf(
      "2 s held: worst |applied - solved| / |solved| %.2e, posture error %.2e rad, triceps_med %.3f, "
      "elbow %.1f Nm\n",
      worst, (w.q(d.get()) - target).norm(), triceps, w.torques()(3));
  EXPECT_LT(worst, 0.01);
  EXPECT_LT((w.q(d.get()) - target).norm(), 0.05);
  EXPECT_GT(w.torques()(3), 0.0);  // the elbow holds the forearm and sprayer up: flexion
  EXPECT_GT(triceps, 0.005);       // yet its extensors work: the stiffness's co-contraction
}

}  // namespace
}  // namespace mocaman
