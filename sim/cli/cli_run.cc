#include <cstdio>
#include <iostream>
#include <memory>

#include "sim/cli/cli.h"
#include "sim/cli/cli_video_options.h"
#include "sim/io/output_dir.h"
#include "sim/runner/run.h"
#include "sim/runner/validate.h"

namespace mocaman {
namespace {

struct RunArgs {
  std::string scenario, output;
  std::vector<std::string> set;
  long long seed = -1;
  double log_rate = -1.0;
  std::string gains;
  bool quiet = false, force = false;
  VideoArgs video;
};

int runCommand(const RunArgs& a) {
  ScenarioOverrides ov{a.set, a.seed, a.log_rate, a.gains};
  Scenario sc;
  MjModelPtr model;  // outlives the run: a renderer's GL context is made from it
  std::unique_ptr<VideoRecorder> video;
  std::string dir;
  const bool progress = !a.quiet && interactiveTerminal();
  try {  // every check before anything is written
    sc = loadScenario(a.scenario, ov);
    model = checkScenario(sc);
    if (!a.video.path.empty())
      video = std::make_unique<VideoRecorder>(model.get(), videoOptions(a.video, progress), sc.duration_s);
    dir = a.output.empty() ? "runs/" + sc.name : a.output;
    prepareOutputDir(dir, a.force);
  } catch (const std::exception& e) {
    std::cerr << "mocaman run: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (video && !a.quiet) std::fprintf(stderr, "rendering with OSMesa: %s\n", video->glRenderer().c_str());
  RunOptions opt;
  opt.output_dir = dir;
  opt.progress = progress;
  opt.observer = video.get();
  opt.compiled = model.get();
  const RunResult r = Run(sc, opt).execute();
  if (video) video->finish();
  if (!a.quiet) {
    std::printf("%s: %.1f s simulated in %.1f s (real-time factor %.2fx) -> %s/\n", sc.name.c_str(), r.sim_time_s,
                r.wall_time_s, r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0, dir.c_str());
    for (const auto& [k, v] : r.metrics)
      if (k.rfind("paint.", 0) == 0 || k.rfind("base.", 0) == 0 || k.rfind("human.", 0) == 0 ||
          k.rfind("limits.", 0) == 0)
        std::printf("  %-36s %.4g\n", k.c_str(), v);
  }
  if (r.exit_code == kExitRunFailed)
    std::cerr << "mocaman run: " << r.failure << " (partial results kept in " << dir << ")\n";
  for (const std::string& f : r.failed_expectations) std::cerr << "mocaman run: expectation failed: " << f << "\n";
  return r.exit_code;
}

}  // namespace

void registerRun(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario headless and write its trajectory, events and metrics");
  cmd->add_option("SCENARIO", a->scenario, "scenario YAML file")->required();
  cmd->add_option("-o,--output", a->output, "output directory (default runs/<scenario name>)");
  cmd->add_option("--set", a->set,
                  "override a field: KEY=VALUE (repeatable), e.g. controller.impedance.stiffness_linear_N_per_m=800");
  cmd->add_option("--seed", a->seed, "random seed of the sensor noise");
  cmd->add_option("--gains", a->gains, "gains file in place of the scenario's controller.gains");
  cmd->add_option("--log-rate", a->log_rate, "trajectory rows per second of simulated time");
  cmd->add_flag("--quiet", a->quiet, "no progress or summary");
  cmd->add_flag("--force", a->force, "replace the results in an existing output directory");
  cmd->add_option("--video", a->video.path, "also render the run to this MP4 file");
  addVideoOptions(cmd, a->video);
  cmd->callback([a] { setExitCode(runCommand(*a)); });
}

}  // namespace mocaman
