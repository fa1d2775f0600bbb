// Subcommand registration for the mocaman program (exit codes: sim/runner/exit_codes.h).
#pragma once
#include <CLI/CLI.hpp>

#include <functional>

#include "sim/runner/exit_codes.h"

namespace mocaman {

// Route MuJoCo's warnings away from MUJOCO_LOG.TXT and its errors to one stderr line + exit 3.
void installMujocoHandlers();

// Each subcommand stores its exit code here from its callback.
void setExitCode(int code);
int exitCode();
// Runs a command's body: its return value is the exit code; an exception is one stderr line
// "mocaman COMMAND: what" and exit 2 (bad input).
void runGuarded(const char* command, const std::function<int()>& body);

void registerModelInfo(CLI::App& app);
void registerRun(CLI::App& app);
void registerCompare(CLI::App& app);
void registerSweep(CLI::App& app);
void registerRender(CLI::App& app);
void registerBench(CLI::App& app);
void registerExport(CLI::App& app);
void registerPlot(CLI::App& app);
void registerReplay(CLI::App& app);
void registerXcorr(CLI::App& app);
void registerExperiment(CLI::App& app);
void registerView(CLI::App& app);

}  // namespace mocaman
