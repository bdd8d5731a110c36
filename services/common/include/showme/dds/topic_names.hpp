// The names of showme's topics. Types evolve by a version in the name (v2), never in place.
#pragma once

#include <string>
#include <string_view>

namespace showme::dds::topics {

inline constexpr std::string_view kElementPoses = "showme/v2/element_poses";
inline constexpr std::string_view kSceneGraphs = "showme/v2/scene_graphs";
inline constexpr std::string_view kSegmentations = "showme/v2/segmentations";
inline constexpr std::string_view kTaskPlans = "showme/v2/task_plans";
inline constexpr std::string_view kTrajectoryCommands = "showme/v2/trajectory_commands";
inline constexpr std::string_view kTrajectoryResults = "showme/v2/trajectory_results";
inline constexpr std::string_view kJointStates = "showme/v2/joint_states";
inline constexpr std::string_view kGripperCommands = "showme/v2/gripper_commands";
inline constexpr std::string_view kNodeStatuses = "showme/v2/node_statuses";

// Request/reply topics of a service: showme/v2/<service>/request and .../reply.
[[nodiscard]] std::string service_request(std::string_view service);
[[nodiscard]] std::string service_reply(std::string_view service);

}  // namespace showme::dds::topics
