#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "sim/cli/cli.h"
#include "sim/io/interrupt.h"
#include "sim/io/output_dir.h"
#include "sim/sweep/sweep.h"

namespace mocaman {
namespace {

struct SweepArgs {
  std::string file, output, shard;
  int jobs = 1, threads_per_run = 1;
  double progress_interval_s = 30.0;
  bool resume = false, force = false, trajectories = false, quiet = false, progress = false;
  std::vector<std::string> merge;
};

int sweepCommand(const SweepArgs& a) {
  {
    const SweepSpec spec = loadSweep(a.file);
    const std::string dir = a.output.empty() ? "runs/sweeps/" + spec.name : a.output;
    if (!a.merge.empty()) {
      const int missing = mergeSweepResults(spec, a.merge, dir, a.force);
      std::printf("merged %zu shard(s) into %s/results.csv (%d of %zu runs missing)\n", a.merge.size(), dir.c_str(),
                  missing, expandSweep(spec).size());
      return kExitOk;
    }
    SweepOptions opt;
    opt.output_dir = dir;
    opt.jobs = a.jobs;
    if (a.shard == "slurm") {
      shardFromSlurm(opt.shard, opt.shards);
    } else if (!a.shard.empty()) {
      const auto slash = a.shard.find('/');
      try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        opt.shard = std::stoi(a.shard.substr(0, slash));
        opt.shards = std::stoi(a.shard.substr(slash + 1));
      } catch (const std::exception&) {
        throw ConfigError("--shard " + a.shard + ": expected I/N");
      }
    }
    opt.resume = a.resume;
    opt.force = a.force;
    opt.trajectories = a.trajectories;
    opt.threads_per_run = a.threads_per_run;
    // A terminal gets a live line; a batch log (no terminal) plain lines, unless CI is set;
    // --progress forces the lines, --quiet silences both.
    const bool terminal = interactiveTerminal();
    opt.progress = !a.quiet && terminal;
    if (a.progress_interval_s <= 0 || !std::isfinite(a.progress_interval_s))
      throw ConfigError("--progress-interval must be > 0 s");
    const bool batch_lines = !terminal && !std::getenv("CI");
    if (!a.quiet && (a.progress || batch_lines)) opt.progress_every_s = a.progress_interval_s;
    const int failed = runSweep(spec, opt);
    if (const int sig = stopSignal()) return kExitSignalBase + sig;
    if (!a.quiet)
      std::printf("sweep %s: results in %s/results.csv (%d run(s) failed)\n", spec.name.c_str(), dir.c_str(), failed);
    return kExitOk;
  }
}

}  // namespace

void registerSweep(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a parameter sweep of a scenario (parallel, resumable, shardable)");
  cmd->add_option("SWEEP", a->file, "sweep YAML file (scenarios/README.md)")->required();
  cmd->add_option("-o,--output", a->output, "output directory (default runs/sweeps/<name>)");
  cmd->add_option("-j,--jobs", a->jobs, "cores to use: -j / --threads-per-run runs at a time");
  cmd->add_option("--threads-per-run", a->threads_per_run,
                  "1 (default): each run one thread, noise drawn in its loop; N > 1: noise drawn ahead by "
                  "helper threads, each run counted as N cores (the same results)");
  cmd->add_option("--shard", a->shard,
                  "run slice I of N (I/N, 0-based), or 'slurm': this Slurm array task's slice (0- or 1-based "
                  "arrays) (default: every run)");
  cmd->add_flag("--progress", a->progress, "plain progress lines even in CI (a terminal gets a live line anyway)");
  cmd->add_option("--progress-interval", a->progress_interval_s, "seconds between progress lines (default 30)");
  cmd->add_flag("--resume", a->resume, "skip the runs already in results.csv");
  cmd->add_flag("--force", a->force, "start over when results.csv exists (with --merge: replace it)");
  cmd->add_flag("--trajectories", a->trajectories, "also write each run's files under runs/<id>/");
  cmd->add_flag("--quiet", a->quiet, "no progress or summary");
  cmd->add_option("--merge", a->merge, "join the results.csv of these shard directories into -o")->expected(1, -1);
  cmd->callback([a] { runGuarded("sweep", [a] { return sweepCommand(*a); }); });
}

}  // namespace mocaman
