#include "sim/tasks/task_factory.h"

#include "sim/tasks/painting/painting_task.h"
#include "sim/world/world.h"

namespace mocaman {

const char* taskName(TaskKind kind) { return kind == TaskKind::kCarry ? "carry" : "painting"; }

std::unique_ptr<Task> makeTask(const TaskConfig& config, const World& world) {
  switch (config.kind) {
    case TaskKind::kCarry:
      return std::make_unique<CarryTask>(world.model(), world.data(), config.carry, world.grasp().toolBody());
    case TaskKind::kPainting: break;
  }
  return std::make_unique<PaintingTask>(world.model(), world.data(), config.paint);
}

}  // namespace mocaman
