#include "sim/world/mujoco_guard.h"

#include <csetjmp>
#include <cstring>

namespace mocaman {
namespace {

// Armed per thread: a sweep steps one run a thread, and an error belongs to the run that raised it.
struct Guard {
  std::jmp_buf env;
  char message[512];
};
thread_local Guard* t_guard = nullptr;

// Kept apart from guardedStep so that no C++ object with a destructor lives in the frame that
// calls setjmp: longjmp leaves only MuJoCo's C frames and this one.
bool stepUnderGuard(const mjModel* m, mjData* d, Guard& g) {
  if (setjmp(g.env) != 0) return false;
  mj_step(m, d);
  return true;
}

}  // namespace

bool guardedStep(const mjModel* m, mjData* d, std::string& error) {
  Guard g;
  g.message[0] = '\0';
  Guard* const outer = t_guard;
  t_guard = &g;
  const bool ok = stepUnderGuard(m, d, g);
  t_guard = outer;
  if (ok) return true;
  d->pstack = 0;  // the jump skipped the frees of the step's stack frames
  error = g.message;
  return false;
}

void jumpToGuard(const char* msg) {
  Guard* const g = t_guard;
  if (g == nullptr) return;
  std::strncpy(g->message, msg, sizeof g->message - 1);
  g->message[sizeof g->message - 1] = '\0';
  t_guard = nullptr;  // an error while leaving is the process's, not this step's
  std::longjmp(g->env, 1);
}

}  // namespace mocaman
