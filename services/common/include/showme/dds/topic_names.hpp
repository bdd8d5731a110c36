// The names of showme's topics. Types evolve by a version in the name (v1), never in place.
#pragma once

#include <string>
#include <string_view>

namespace showme::dds::topics {

inline constexpr std::string_view kElementPoses = "showme/v1/element_poses";
inline constexpr std::string_view kSceneGraphs = "showme/v1/scene_graphs";
inline constexpr std::string_view kSegmentations = "showme/v1/segmentations";
inline constexpr std::string_view kTaskPlans = "showme/v1/task_plans";
inline constexpr std::string_view kTrajectoryCommands = "showme/v1/trajectory_commands";
inline constexpr std::string_view kTrajectoryResults = "showme/v1/trajectory_results";
inline constexpr std::string_view kJointStates = "showme/v1/joint_states";
inline constexpr std::string_view kGripperCommands = "showme/v1/gripper_commands";
inline constexpr std::string_view kNodeStatuses = "showme/v1/node_statuses";

// Request/reply topics of a service: showme/v1/<service>/request and .../reply.
[[nodiscard]] std::string service_request(std::string_view service);
[[nodiscard]] std::string service_reply(std::string_view service);

}  // namespace showme::dds::topics
