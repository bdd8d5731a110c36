#include "showme/dataset/task_catalog.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "showme/core/error.hpp"

namespace showme::dataset {

const std::vector<TaskInfo>& all_tasks() {
  static const std::vector<TaskInfo> kTasks{
      {Task::kMoveCup, Context::kKitchen, 1, "move_cup", "move a cup and put it down away from the other objects"},
      {Task::kMoveTrayWithCups, Context::kKitchen, 2, "move_tray_with_cups", "move a tray with two cups on it"},
      {Task::kToast, Context::kKitchen, 3, "toast", "clink glass_1 against glass_2 and put it back"},
      {Task::kCupsOnTray, Context::kKitchen, 4, "cups_on_tray", "put two cups on a tray, one after the other"},
      {Task::kCleanCooker, Context::kKitchen, 5, "clean_cooker", "wipe a cooker with a sponge, back and forth"},
      {Task::kMoveProfile, Context::kWorkshop, 1, "move_profile",
       "move a profile and put it down away from the other objects"},
      {Task::kMoveAssembly, Context::kWorkshop, 2, "move_assembly", "move a profile fitted in an angle joint"},
      {Task::kMarkProfile, Context::kWorkshop, 3, "mark_profile", "press a profile onto an ink pad and put it back"},
      {Task::kWeighAndBox, Context::kWorkshop, 4, "weigh_and_box",
       "weigh a profile on a scale, let go, then put it in a box holding other profiles"},
      {Task::kPolishStone, Context::kWorkshop, 5, "polish_stone", "polish a stone with a cloth, back and forth"},
  };
  return kTasks;
}

const TaskInfo& task_info(Task task) {
  const auto& tasks = all_tasks();
  const auto found =
      std::find_if(tasks.begin(), tasks.end(), [task](const TaskInfo& info) { return info.task == task; });
  if (found == tasks.end()) throw Error(fmt::format("unknown task value {}", static_cast<int>(task)));
  return *found;
}

Task task_from_name(std::string_view name) {
  std::vector<std::string_view> names;
  for (const auto& info : all_tasks()) {
    if (info.name == name) return info.task;
    names.push_back(info.name);
  }
  throw InvalidInputError(fmt::format("unknown task '{}'; the tasks are {}", name, fmt::join(names, ", ")));
}

std::string_view context_name(Context context) { return context == Context::kKitchen ? "kitchen" : "workshop"; }

}  // namespace showme::dataset
