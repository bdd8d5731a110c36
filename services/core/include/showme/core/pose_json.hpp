// A pose as every showme JSON file writes it, {"position": [x, y, z], "orientation": [qx, qy, qz,
// qw]}, in both directions: the segmentation, the replica record and the services' state files.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "showme/core/pose.hpp"

namespace showme {

[[nodiscard]] nlohmann::ordered_json pose_json(const Pose& pose);

// Throws InvalidInputError "<where>: <problem>" unless `json` is such a pose with finite numbers
// and a quaternion of unit norm (within 1e-6).
[[nodiscard]] Pose read_pose_json(const nlohmann::ordered_json& json, const std::string& where);

}  // namespace showme
