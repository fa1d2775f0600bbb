// A virtual worker: anthropometry (for Winter's segment table) and motor parameters. Subjects are
// files (scenarios/subjects/: six matching the paper's cohort) or drawn by the population sampler
// over the literature's ranges, seeded.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sim/human/anthropometry.h"

namespace mocaman {

struct Subject {
  std::string name;
  Sex sex = Sex::kMale;
  double height_m = 1.75, mass_kg = 70.0;
  double endpoint_stiffness_N_per_m = 300.0;  // co-contraction: ~200 relaxed to 2000+ co-contracted
  double reaction_time_s = 0.15;              // visuomotor feedback: 100-250 ms
  double motor_noise = 0.02;                  // signal-dependent torque noise (std per unit torque)
  double walking_speed_mps = 0.3, painting_speed_mps = 0.1;
};

// Strict: unknown keys, wrong types, out-of-range values are ConfigError "file:line: field".
Subject loadSubject(const std::string& path);

// Ranges of the population sampler (the literature's; docs/modelling.md).
struct PopulationRanges {
  double height_mean_m = 1.72, height_sd_m = 0.101;  // the paper's cohort
  double mass_mean_kg = 65.2, mass_sd_kg = 16.2;
  double stiffness_lo = 200.0, stiffness_hi = 2000.0;  // log-uniform
  double reaction_lo_s = 0.10, reaction_hi_s = 0.25;
  double walking_lo_mps = 0.2, walking_hi_mps = 0.6;
  double painting_lo_mps = 0.05, painting_hi_mps = 0.25;
};

// n subjects, alternating sex, deterministic for a seed; heights and masses clipped to +-2.5 sd.
std::vector<Subject> samplePopulation(int n, uint64_t seed, const PopulationRanges& ranges = {});

}  // namespace mocaman
