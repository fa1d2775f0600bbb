// Subcommand registration for the mocaman program and the shared exit-code contract:
// 0 ran and met expectations, 1 an expectation failed, 2 bad input, 3 the run failed.
#pragma once
#include <CLI/CLI.hpp>

namespace mocaman {

constexpr int kExitOk = 0;
constexpr int kExitExpectationFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitRunFailed = 3;

// Route MuJoCo's warnings away from MUJOCO_LOG.TXT and its errors to one stderr line + exit 3.
void installMujocoHandlers();

// Each subcommand stores its exit code here from its callback.
void setExitCode(int code);
int exitCode();

void registerModelInfo(CLI::App& app);
void registerRun(CLI::App& app);
void registerCompare(CLI::App& app);
void registerSweep(CLI::App& app);
void registerRender(CLI::App& app);
void registerBench(CLI::App& app);

}  // namespace mocaman
