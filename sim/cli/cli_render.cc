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

struct RenderArgs {
  std::string scenario;
  std::vector<std::string> set;
  long long seed = -1;
  bool quiet = false;
  VideoArgs video;
};

int renderCommand(const RenderArgs& a) {
  Scenario sc;
  MjModelPtr model;  // outlives the run: the renderer's GL context was made from it
  std::unique_ptr<VideoRecorder> video;
  try {
    sc = loadScenario(a.scenario, ScenarioOverrides{a.set, a.seed, -1.0, {}});
    if (a.video.path.empty()) throw std::runtime_error("-o FILE.mp4 is required");
    model = checkScenario(sc);
    video = std::make_unique<VideoRecorder>(model.get(), videoOptions(a.video, !a.quiet && interactiveTerminal()),
                                            sc.duration_s);
  } catch (const std::exception& e) {
    std::cerr << "mocaman render: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!a.quiet) std::fprintf(stderr, "rendering with OSMesa: %s\n", video->glRenderer().c_str());
  RunOptions opt;
  opt.observer = video.get();
  opt.compiled = model.get();
  Run real(sc, opt);
  const RunResult r = real.execute();
  try {
    video->finish();
  } catch (const std::exception& e) {
    std::cerr << "mocaman render: " << e.what() << "\n";
    return kExitRunFailed;
  }
  if (!a.quiet) std::printf("%s: %ld frames -> %s\n", sc.name.c_str(), video->frames(), a.video.path.c_str());
  if (r.exit_code == kExitRunFailed) std::cerr << "mocaman render: " << r.failure << "\n";
  return r.exit_code == kExitRunFailed ? kExitRunFailed : kExitOk;
}

}  // namespace

void registerRender(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scenario run offscreen (OSMesa) to an H.264 MP4");
  cmd->add_option("SCENARIO", a->scenario, "scenario YAML file")->required();
  cmd->add_option("-o,--output", a->video.path, "output MP4 file")->required();
  cmd->add_option("--set", a->set, "override a field: KEY=VALUE (repeatable)");
  cmd->add_option("--seed", a->seed, "random seed of the sensor noise");
  cmd->add_flag("--quiet", a->quiet, "no progress or summary");
  addVideoOptions(cmd, a->video);
  cmd->callback([a] { setExitCode(renderCommand(*a)); });
}

}  // namespace mocaman
