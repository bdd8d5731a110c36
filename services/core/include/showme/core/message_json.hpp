// The messages showme's services exchange (docs/topics.md), one JSON object each, for tools that
// print or store them (`showme echo`). Field names are the domain types' own; poses are written as
// pose_json() writes them, a segmentation as segmentation.json. Write-only: nothing reads them back.
#pragma once

#include <nlohmann/json.hpp>

#include "showme/core/element_poses.hpp"
#include "showme/core/execution.hpp"
#include "showme/core/scene_graph.hpp"
#include "showme/core/segmentation.hpp"
#include "showme/core/task_plan.hpp"
#include "showme/core/trajectory.hpp"

namespace showme {

[[nodiscard]] nlohmann::ordered_json message_json(const FramePoses& poses);
[[nodiscard]] nlohmann::ordered_json message_json(const SceneGraph& graph);
[[nodiscard]] nlohmann::ordered_json message_json(const Segmentation& segmentation);
[[nodiscard]] nlohmann::ordered_json message_json(const TaskPlan& plan);
[[nodiscard]] nlohmann::ordered_json message_json(const TrajectoryCommand& command);
[[nodiscard]] nlohmann::ordered_json message_json(const TrajectoryResult& result);
[[nodiscard]] nlohmann::ordered_json message_json(const JointState& state);
[[nodiscard]] nlohmann::ordered_json message_json(const GripperCommand& command);
[[nodiscard]] nlohmann::ordered_json message_json(const NodeStatus& status);

}  // namespace showme
