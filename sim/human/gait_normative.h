// A normative knee-flexion curve over the gait cycle (right heel strike at 0 %, 2 % steps, deg):
// the mean knee flexion of typically developing subjects walking at their free speed, Schwartz,
// Rozumalski and Trost (2008), "The effect of walking speed on the gait of typically developing
// children", J Biomech 41(8):1639-1650, as tabulated in Pataky's open detrend1d dataset. Its shape
// (loading-response peak ~20 deg at 12 %, extension ~7 deg at 42 %, swing peak ~60 deg at 72 %)
// is that of adults' curves (Winter 2009, Perry and Burnfield 2010); its amplitude at the slow
// speeds of guiding a robot is an overestimate (docs/modelling.md).
#pragma once
#include <array>

namespace mocaman {

constexpr std::array<double, 51> kNormativeKneeFlexion_deg = {
    5.5,  7.9,  11.0, 14.4, 17.2, 18.9, 19.7, 19.6, 18.9, 18.0, 16.9, 15.7, 14.5, 13.2, 12.0, 10.8, 9.8,
    8.8,  7.9,  7.2,  6.8,  6.7,  7.1,  8.0,  9.5,  11.6, 14.4, 18.1, 22.6, 28.0, 34.1, 40.6, 47.0, 52.5,
    56.8, 59.4, 60.5, 60.0, 58.2, 55.0, 50.8, 45.5, 39.5, 32.9, 26.0, 19.0, 12.6, 7.5,  4.5,  3.8,  5.2};

// The curve at a stride fraction (periodic; linear between the tabulated points) [deg].
double normativeKneeFlexion_deg(double stride_fraction);

}  // namespace mocaman
