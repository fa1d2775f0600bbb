// Owning handles for MuJoCo's C objects and a model loader that reports errors as exceptions.
#pragma once
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace mocaman {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Loads an MJCF file. Throws std::runtime_error "<path>: <reason>" (missing file, XML or compile
// error) with MuJoCo's message folded onto one line.
MjModelPtr loadMjModel(const std::string& path);
// The same from MJCF text without includes (a generated model); `what` names it in errors.
MjModelPtr loadMjModelFromString(const std::string& xml, const std::string& what);

// Name -> id, throwing "<what> '<name>' not found in model" when absent.
int mjIdOrThrow(const mjModel* m, mjtObj type, const std::string& name);

}  // namespace mocaman
