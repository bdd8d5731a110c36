#include "showme/executive/task_plan_file.hpp"

#include "showme/bt/activity_tree.hpp"
#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/core/text_file.hpp"

namespace showme::executive {

TaskPlan read_task_plan(const std::filesystem::path& path, const std::string& demonstration) {
  TaskPlan plan;
  plan.demonstration = demonstration;
  plan.behavior_tree_xml = read_text_file(path, "task plan");
  plan.activities = bt::activities_of(bt::load_behavior_tree(plan.behavior_tree_xml, path.string()));
  return plan;
}

}  // namespace showme::executive
