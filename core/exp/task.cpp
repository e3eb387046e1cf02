#include "core/exp/task.h"

#include "core/base/enum_table.h"

namespace kgp::exp {
namespace {

struct TaskInfo {
  TaskKind kind;
  const char* name;
  const char* title;
};

// ORDER TaskKind; the paper's tasks in the paper's order.
constexpr TaskInfo kTasks[] = {
    {TaskKind::kNone, "none", "Own task"},
    {TaskKind::kObstacle, "obstacle", "Obstacle avoidance"},
    {TaskKind::kWall, "wall", "Wall following"},
    {TaskKind::kLight, "light", "Light avoidance"},
};
static_assert(base::IsEnumTable(kTasks, &TaskInfo::kind), "ORDER TaskKind: one row per task, in order");

const TaskInfo* FindTask(std::string_view name) {
  for (const TaskInfo& t : kTasks)
    if (name == t.name) return &t;
  return nullptr;
}

}  // namespace

const char* TaskKindName(TaskKind kind) { return kTasks[static_cast<int>(kind)].name; }

const char* TaskKindTitle(TaskKind kind) { return kTasks[static_cast<int>(kind)].title; }

bool ParseTaskKind(std::string_view name, TaskKind* out) {
  const TaskInfo* t = FindTask(name);
  if (t) *out = t->kind;
  return t != nullptr;
}

std::string TaskKindChoices() {
  std::string list;
  for (int i = 1; i < kTaskKindCount; ++i) list += std::string(i > 1 ? ", " : "") + kTasks[i].name;
  return list + " or " + kTasks[0].name;
}

std::string TaskTitle(std::string_view task) {
  const TaskInfo* t = FindTask(task);
  return t && t->kind != TaskKind::kNone ? t->title : std::string(task);
}

int TaskRank(std::string_view task) {
  const TaskInfo* t = FindTask(task);
  return t && t->kind != TaskKind::kNone ? static_cast<int>(t->kind) : kTaskKindCount;
}

}  // namespace kgp::exp
