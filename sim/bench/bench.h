// `mocaman bench`: in one process, on the same scene and state trajectory, the cost of
// (a) bare mj_step (replaying the recorded states and inputs), (b) the full closed loop per step
// (physics + controller + human + painting + logging at the default rate), (c) the controller's
// update alone, (d) the real-time factor of the whole scenario; with --video, render-only and
// render+encode frames per second. Each as median and [min, max] over repeats. With a
// biomechanical worker in the scenario, (a)/(b) are measured again with the worker switched off.
#pragma once
#include <ostream>
#include <string>
#include <vector>

namespace mocaman {

struct BenchOptions {
  std::string scenario;
  std::vector<std::string> set;  // --set overrides of the scenario
  long steps = 20000;
  int repeats = 9;    // closed-loop runs, each interleaved chunk by chunk with bare replays
  long chunk = 1000;  // steps per pair: the median of many short pairs shrugs off bursts of load
  bool video = false;
  int width = 640, height = 480;
  int frames = 60;
};

// Returns an exit code; throws ConfigError / std::runtime_error for bad input.
int runBench(const BenchOptions& options, std::ostream& out);

}  // namespace mocaman
