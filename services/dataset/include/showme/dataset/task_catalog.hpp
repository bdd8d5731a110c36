// The ten manual tasks of the paper's dataset (Table II): five in a kitchen, their five equivalents
// in a workshop, each with the name the command line and the benchmark files use.
#pragma once

#include <string_view>
#include <vector>

namespace showme::dataset {

enum class Context { kKitchen, kWorkshop };

enum class Task {
  kMoveCup,
  kMoveTrayWithCups,
  kToast,
  kCupsOnTray,
  kCleanCooker,
  kMoveProfile,
  kMoveAssembly,
  kMarkProfile,
  kWeighAndBox,
  kPolishStone
};

struct TaskInfo {
  Task task;
  Context context;
  int number;  // 1..5, the row of Table II
  std::string_view name;
  std::string_view description;
};

// In Table II order: kitchen tasks 1..5, then workshop tasks 1..5.
[[nodiscard]] const std::vector<TaskInfo>& all_tasks();
[[nodiscard]] const TaskInfo& task_info(Task task);
// Throws InvalidInputError naming the valid names when `name` is none of them.
[[nodiscard]] Task task_from_name(std::string_view name);
[[nodiscard]] std::string_view context_name(Context context);  // "kitchen" | "workshop"

}  // namespace showme::dataset
