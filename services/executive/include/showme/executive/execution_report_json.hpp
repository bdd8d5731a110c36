// A replica's record as JSON (replica.json of `showme run`, --report of the executive service):
// every node's last status, the objects' final poses, and how far each placement is from the
// demonstrated one.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "showme/executive/placement_check.hpp"
#include "showme/executive/task_executor.hpp"

namespace showme::executive {

[[nodiscard]] nlohmann::ordered_json to_json(const TaskPlan& plan, const ExecutionReport& report,
                                             const std::vector<PlacementError>& placements);

// One line per placement, e.g. "cup_1 on tray: 0.4 mm and 0.1 deg of yaw from the demonstrated pose".
[[nodiscard]] std::string placement_summary(const std::vector<PlacementError>& placements);

}  // namespace showme::executive
