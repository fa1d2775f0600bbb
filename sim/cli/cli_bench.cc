#include <iostream>
#include <memory>

#include "sim/bench/bench.h"
#include "sim/cli/cli.h"
#include "sim/io/paths.h"

namespace mocaman {

void registerBench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  o->scenario = dataDir() + "/scenarios/painting.yaml";
  CLI::App* cmd = app.add_subcommand(
      "bench", "Measure closed-loop cost against bare mj_step, controller cost, real-time factor, video fps");
  cmd->add_option("SCENARIO", o->scenario, "scenario (default: the painting task)");
  cmd->add_option("--steps", o->steps, "physics steps per repeat");
  cmd->add_option("--repeats", o->repeats, "closed-loop repeats, each interleaved with bare replays");
  cmd->add_option("--chunk", o->chunk, "steps per closed-loop / bare pair (>= 100)");
  cmd->add_option("--set", o->set, "override of the scenario, a.b.c=value (repeatable)");
  cmd->add_flag("--video", o->video, "also measure render-only and render+encode frames per second");
  cmd->add_option("--width", o->width, "video width");
  cmd->add_option("--height", o->height, "video height");
  cmd->callback([o] { runGuarded("bench", [&] { return runBench(*o, std::cout); }); });
}

}  // namespace mocaman
