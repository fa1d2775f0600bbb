#include <mujoco/mujoco.h>

#include <cstdlib>
#include <iostream>

#include "sim/cli/cli.h"

namespace mocaman {
namespace {
int g_exit_code = kExitOk;

void onMujocoError(const char* msg) {
  std::cerr << "mocaman: MuJoCo error: " << msg << "\n";
  std::exit(kExitRunFailed);
}
// Warnings are also counted in mjData::warning, which the runner checks; keep the terminal quiet.
void onMujocoWarning(const char*) {}
}  // namespace

void installMujocoHandlers() {
  mju_user_error = onMujocoError;
  mju_user_warning = onMujocoWarning;
}
void setExitCode(int code) { g_exit_code = code; }

void runGuarded(const char* command, const std::function<int()>& body) {
  try {
    setExitCode(body());
  } catch (const std::exception& e) {
    std::cerr << "mocaman " << command << ": " << e.what() << "\n";
    setExitCode(kExitBadInput);
  }
}
int exitCode() { return g_exit_code; }

}  // namespace mocaman
