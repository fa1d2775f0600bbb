// Co-contraction: the shared tension that renders the endpoint stiffness beyond what the net
// torque's tension gives, checked against the stiffness model it inverts; capped by the strength
// ceiling in the arm; charged to the agonist in the proxies.
#include <gtest/gtest.h>

#include "sim/human/worker.h"

namespace mocaman {
namespace {

TEST(CoContraction, TheTensionRendersTheStiffnessAskedFor) {
  const Vec4 tau(6.0, -2.0, 0.5, 3.0), jtj(0.30, 0.25, 0.02, 0.09);
  const double beta = 4.0;
  for (double k_e : {250.0, 300.0, 1500.0}) {
    const Vec4 c = cocontraction_Nm(tau, jtj, k_e, beta);
    int shared = 0;
    for (int i = 0; i < 4; ++i) {
      EXPECT_GE(c(i), 0.0);
      // K0 + beta (|tau| + 2 c) is k_e (J^T J)_ii wherever the net torque alone falls short
      const double rendered = kRelaxedEndpointStiffness_N_per_m * jtj(i) + beta * (std::abs(tau(i)) + 2.0 * c(i));
      const double asked = k_e * jtj(i);
      if (c(i) > 0.0) {
        EXPECT_NEAR(rendered, asked, 1e-9 * asked) << k_e << " joint " << i;
        ++shared;
      } else {
        EXPECT_GE(rendered, asked) << k_e << " joint " << i;  // the torque's own tension suffices
      }
    }
    if (k_e == 1500.0) {
      EXPECT_EQ(shared, 4);
    }  // (1300 * 0.02) / 4 = 6.5 Nm > 2 |0.5|: every joint
  }
  // the analytic value: shoulder flexion at 1500 N/m, (1300 * 0.30 / 4 - 6) / 2
  EXPECT_NEAR(cocontraction_Nm(tau, jtj, 1500.0, beta)(0), (1300.0 * 0.30 / 4.0 - 6.0) / 2.0, 1e-12);
  // the relaxed arm, or anything below it, costs nothing
  for (double k_e : {kRelaxedEndpointStiffness_N_per_m, 150.0, 0.0})
    EXPECT_EQ(cocontraction_Nm(Vec4::Zero(), jtj, k_e, beta), Vec4::Zero()) << k_e;
  // a stiffer arm, or a less stiff muscle (smaller beta), costs more
  EXPECT_GT(cocontraction_Nm(tau, jtj, 1500.0, beta)(0), cocontraction_Nm(tau, jtj, 600.0, beta)(0));
  EXPECT_GT(cocontraction_Nm(tau, jtj, 1500.0, 2.0)(0), cocontraction_Nm(tau, jtj, 1500.0, 8.0)(0));
}

TEST(CoContraction, TheStrengthCeilingCapsBothMusclesOfThePair) {
  const Sex sex = Sex::kFemale;
  const double flex = 0.5;
  const double mvc0 = maxVoluntaryTorque_Nm(sex, 0, flex, 1.0), mvc3_ext = maxVoluntaryTorque_Nm(sex, 3, flex, -1.0);
  const Vec4 tau(mvc0 - 1.0, 0.0, 0.0, -(mvc3_ext - 2.0));
  const Vec4 c = cocontractionWithinStrength_Nm(Vec4::Constant(1000.0), tau, sex, flex);
  EXPECT_DOUBLE_EQ(c(0), 1.0);  // the flexors at their ceiling
  EXPECT_DOUBLE_EQ(c(3), 2.0);  // the elbow extensors at theirs
  // without torque, the pair's ceiling limits (rotation: 0.5 x flexion either way)
  EXPECT_DOUBLE_EQ(c(2), maxVoluntaryTorque_Nm(sex, 2, flex, 1.0));
  const Vec4 small(0.3, 0.2, 0.1, 0.4);
  EXPECT_EQ(cocontractionWithinStrength_Nm(small, tau, sex, flex), small);  // below the ceiling: untouched
}

TEST(CoContraction, TheProxiesChargeTheAgonistAndNeverExceed100) {
  Subject s;
  WorkerState w;
  w.q = Vec4(0.3, 0.2, 0.0, 0.6);
  w.tau = Vec4(-5.0, 4.0, -2.0, 7.0);  // extending the shoulder: its flexors only co-contract
  w.cocontraction_Nm = Vec4(3.0, 1.0, 0.5, 2.0);
  setLoadProxies(w, s);
  EXPECT_NEAR(w.shoulder_flex_pct_mvc, 100.0 * 3.0 / shoulderFlexionMvc_Nm(s.sex, 0.3), 1e-12);
  EXPECT_NEAR(w.elbow_flex_pct_mvc, 100.0 * 9.0 / elbowFlexionMvc_Nm(s.sex), 1e-12);
  EXPECT_NEAR(w.shoulder_abd_pct_mvc, 100.0 * 5.0 / maxVoluntaryTorque_Nm(s.sex, 1, 0.3, 1.0), 1e-12);
  EXPECT_NEAR(w.shoulder_rot_pct_mvc, 100.0 * 2.5 / maxVoluntaryTorque_Nm(s.sex, 2, 0.3, -1.0), 1e-12);
  // the most co-contraction the ceiling lets through, at every torque up to the ceiling: 100 at most
  for (double frac = 0.0; frac <= 1.0; frac += 0.0625) {
    w.tau = frac * Vec4(shoulderFlexionMvc_Nm(s.sex, 0.3), maxVoluntaryTorque_Nm(s.sex, 1, 0.3, 1.0),
                        -maxVoluntaryTorque_Nm(s.sex, 2, 0.3, -1.0), elbowFlexionMvc_Nm(s.sex));
    w.cocontraction_Nm = cocontractionWithinStrength_Nm(Vec4::Constant(1e3), w.tau, s.sex, 0.3);
    setLoadProxies(w, s);
    for (double pct : {w.shoulder_flex_pct_mvc, w.elbow_flex_pct_mvc, w.shoulder_abd_pct_mvc, w.shoulder_rot_pct_mvc}) {
      EXPECT_LE(pct, 100.0) << frac;
      // from half the ceiling on the agonist's room is the limit (below it, at the elbow, the
      // weaker extensors': 0.7 x)
      if (frac >= 0.5) {
        EXPECT_NEAR(pct, 100.0, 1e-9) << frac;
      }
    }
  }
}

}  // namespace
}  // namespace mocaman
