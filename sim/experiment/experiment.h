// The paper's experiment (Sec. IV-V, Table I): each subject paints the task twice, with MOCA-MAN
// (the guided scenario, e.g. scenarios/painting.yaml, with the subject's biomechanical worker)
// and without it (scenarios/painting_alone.yaml: the same worker alone, `robot: none`). Both are
// ordinary scenarios run by the runner: the experiment does not know how a condition is simulated.
// Phase 1 (locomotion) is the script's walk step and phase 2 (painting) its trace steps, both cut
// from events.csv the same way in both conditions. Per subject: the load proxies (AD: shoulder
// flexion torque in % of the maximum voluntary torque; BC: elbow flexion, %) mean and max in phase
// 2, their reduction (without - with) / without x 100, and the joint cross-correlations r* of the
// knee in phase 1 and the shoulder and elbow in phase 2 (sim/analysis/xcorr.h).
#pragma once
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"

namespace mocaman {

// A condition: a scenario file (resolved path) and its overrides (`a.b=value`).
struct Condition {
  std::string scenario;
  std::vector<std::string> set;
};

struct ExperimentSpec {
  std::string file, name;
  Condition with, without;
  std::vector<std::string> subjects;  // resolved paths of subject files
};

// Strict: unknown keys, missing files and bad values are ConfigError "file:line: field".
// extra_set (the command line's --set) applies to both conditions.
ExperimentSpec loadExperiment(const std::string& path, const std::vector<std::string>& extra_set = {});

// The condition's scenario for one subject (its overrides, then human.subject).
Scenario conditionScenario(const Condition& c, const std::string& subject);

struct PhaseWindows {
  double loco_from_s = 0, loco_to_s = 0, paint_from_s = 0, paint_to_s = 0;
};
// From a run's events.csv: the walk step, and the first trace step to the end of the last.
PhaseWindows phaseWindows(const std::string& events_csv);

struct SubjectRow {
  std::string subject;
  double ad_mean_with = 0, ad_mean_without = 0, ad_max_with = 0, ad_max_without = 0;
  double bc_mean_with = 0, bc_mean_without = 0, bc_max_with = 0, bc_max_without = 0;
  double r_kn = 0, r_sh = 0, r_el = 0;
  std::vector<double> R_kn, R_sh, R_el;  // R(k), k = -100..100 (xcorr.h), for the figure
  PhaseWindows with_phases, without_phases;
  double delta(double with, double without) const { return without > 0 ? 100.0 * (without - with) / without : 0.0; }
};

// The row of one subject from its two run directories.
SubjectRow compareConditions(const std::string& subject, const std::string& with_dir, const std::string& without_dir);

// The phase windows of every run (phases.csv: the figures shade and cut by them).
std::string phasesCsv(const std::vector<SubjectRow>& rows);

// R(tau) of the three joints over the normalised lag, one row per lag (xcorr_<subject>.csv).
std::string xcorrCsv(const SubjectRow& row);

std::string table1Csv(const std::vector<SubjectRow>& rows);
std::string table1Markdown(const std::vector<SubjectRow>& rows);

struct ExperimentOptions {
  std::string output_dir;
  int jobs = 1;
  bool force = false, progress = false, plots = true;
};

// Runs every subject in both conditions (jobs in parallel), writes each run's directory, then
// table1.csv, table1.md and the figures. Returns the number of runs that failed.
int runExperiment(const ExperimentSpec& spec, const ExperimentOptions& options);

}  // namespace mocaman
