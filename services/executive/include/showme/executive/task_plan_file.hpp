// A task plan from a task.xml file, for an executive told to run a file instead of the plan the
// analysis publishes: the Behavior Tree as written, and the activities read back from it.
#pragma once

#include <filesystem>
#include <string>

#include "showme/core/task_plan.hpp"

namespace showme::executive {

// The plan of `demonstration` in `path`. Throws what read_text_file throws, or InvalidInputError
// for a tree that does not load.
[[nodiscard]] TaskPlan read_task_plan(const std::filesystem::path& path, const std::string& demonstration);

}  // namespace showme::executive
