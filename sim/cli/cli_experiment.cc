// mocaman experiment FILE: the paper's with/without experiment (sim/experiment/experiment.h).
#include <cstdio>
#include <memory>

#include "sim/cli/cli.h"
#include "sim/experiment/experiment.h"
#include "sim/io/output_dir.h"

namespace mocaman {
namespace {

struct ExperimentArgs {
  std::string file, output;
  std::vector<std::string> set;
  int jobs = 1;
  bool force = false, quiet = false, no_plots = false;
};

int experimentCommand(const ExperimentArgs& a) {
  const ExperimentSpec spec = loadExperiment(a.file, a.set);
  ExperimentOptions o;
  o.output_dir = a.output.empty() ? "runs/experiment_" + spec.name : a.output;
  o.jobs = a.jobs;
  o.force = a.force;
  o.progress = !a.quiet && interactiveTerminal();
  o.plots = !a.no_plots;
  const int failed = runExperiment(spec, o);
  if (failed) return kExitRunFailed;
  if (!a.quiet) std::printf("%s/table1.csv, table1.md written\n", o.output_dir.c_str());
  return kExitOk;
}

}  // namespace

void registerExperiment(CLI::App& app) {
  auto a = std::make_shared<ExperimentArgs>();
  CLI::App* cmd = app.add_subcommand(
      "experiment", "The paper's experiment: every subject with and without MOCA-MAN, Table I and its figures");
  cmd->add_option("FILE", a->file, "experiment file (scenarios/experiments/paper.yaml)")->required();
  cmd->add_option("-o,--output", a->output, "experiment directory (default runs/experiment_<name>)");
  cmd->add_option("-j,--jobs", a->jobs, "runs in parallel")->check(CLI::Range(1, 256));
  cmd->add_option("--set", a->set, "override of the guided scenario, a.b.c=value (repeatable)");
  cmd->add_flag("--force", a->force, "replace an existing experiment directory");
  cmd->add_flag("--quiet", a->quiet, "no progress and no summary line");
  cmd->add_flag("--no-plots", a->no_plots, "skip the figures");
  cmd->callback([a] { runGuarded("experiment", [a] { return experimentCommand(*a); }); });
}

}  // namespace mocaman
