// The paper's tasks (section 3.6), one table: the names experiment files and `kgp eval
// --classify` use, the titles reports show, and their order. Adding a task is one row in
// task.cpp (and its behaviour rules in behaviour.cpp).
#ifndef KGP_EXP_TASK_H
#define KGP_EXP_TASK_H

#include <string>
#include <string_view>

namespace kgp::exp {

/// Which of the paper's tasks an experiment is (experiment/1 `task.behaviour`): it selects the
/// behaviour types' rules. kNone: a task of the user's own, with no behaviour types.
enum class TaskKind { kNone, kObstacle, kWall, kLight, kCount };
inline constexpr int kTaskKindCount = static_cast<int>(TaskKind::kCount);

/// "none", "obstacle", "wall", "light".
const char* TaskKindName(TaskKind kind);
/// "Obstacle avoidance", "Wall following", "Light avoidance" ("Own task" for kNone).
const char* TaskKindTitle(TaskKind kind);
/// Parses a TaskKindName(); false (and *out unchanged) for anything else.
bool ParseTaskKind(std::string_view name, TaskKind* out);
/// The accepted names, for messages: "obstacle, wall, light or none".
std::string TaskKindChoices();

/// A report's task (a TaskKindName, or an experiment's name for a task of the user's own): its
/// title, and its rank for ordering (the paper's tasks first, in the paper's order).
std::string TaskTitle(std::string_view task);
int TaskRank(std::string_view task);

}  // namespace kgp::exp

#endif
