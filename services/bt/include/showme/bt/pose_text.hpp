// Poses as the text of a BehaviorTree.CPP port: "x;y;z;qx;qy;qz;qw" (';' separated, as BT.CPP's
// convertFromString for custom types), and a pose list as such poses separated by '|'.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "showme/core/pose.hpp"

namespace showme::bt {

// Tolerance on |q| - 1: poses come from normalized quaternions, so anything further off is a
// corrupted or hand-edited value, not rounding.
inline constexpr double kUnitQuaternionTolerance = 1e-6;

// Every number is printed with 17 significant digits, so parse_pose(format_pose(p)) == p exactly.
// Both throw showme::InvalidInputError for a non-finite pose or a quaternion that is not unit
// (formatting such a pose would write a file that the loader rejects).
[[nodiscard]] std::string format_pose(const Pose& pose);
[[nodiscard]] std::string format_pose_list(const std::vector<Pose>& poses);

// Throw showme::InvalidInputError (message without location; the caller adds file and line) for
// anything but seven finite numbers forming a unit quaternion. Spaces around numbers are allowed.
// The empty text is the empty list.
[[nodiscard]] Pose parse_pose(std::string_view text);
[[nodiscard]] std::vector<Pose> parse_pose_list(std::string_view text);

}  // namespace showme::bt
