// Which task a scenario runs (`task:`), with each task's own configuration block.
#pragma once
#include <memory>
#include <string>

#include "sim/tasks/carry/carry_task.h"
#include "sim/tasks/painting/painter.h"
#include "sim/tasks/task.h"

namespace mocaman {

class World;

enum class TaskKind { kPainting, kCarry };

struct TaskConfig {
  TaskKind kind = TaskKind::kPainting;
  PaintConfig paint;  // scenario block `painting:`
  CarryConfig carry;  // scenario block `carry:`
};

const char* taskName(TaskKind kind);

// Builds the task on a world after its first mj_forward. Throws std::runtime_error for names
// the scene lacks.
std::unique_ptr<Task> makeTask(const TaskConfig& config, const World& world);

}  // namespace mocaman
