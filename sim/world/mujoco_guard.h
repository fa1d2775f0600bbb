// A physics step that survives mju_error. MuJoCo's fatal errors (a stack overflow, an exhausted
// constraint buffer it cannot report by a warning) call the process's mju_user_error, which must
// not return into MuJoCo and cannot throw through its C frames. Inside guardedStep the handler
// jumps back out of mj_step instead (jumpToGuard), so the error ends one run, with its partial
// output, rather than the process (or, in a sweep, every other run with it).
#pragma once
#include <mujoco/mujoco.h>

#include <string>

namespace mocaman {

// mj_step(m, d); false with `error` set when MuJoCo raised an error inside it. d is then
// mid-step (its stack reset): read it, never step it again.
bool guardedStep(const mjModel* m, mjData* d, std::string& error);

// For mju_user_error handlers: when this thread is inside guardedStep, leaves MuJoCo for it with
// `msg` and does not return; otherwise returns (the handler then ends the process its own way).
void jumpToGuard(const char* msg);

}  // namespace mocaman
