#include "showme/core/pose_json.hpp"

#include <fmt/format.h>

#include <cmath>

#include "showme/core/error.hpp"

namespace showme {
namespace {

constexpr double kUnitNormTolerance = 1e-6;

}  // namespace

nlohmann::ordered_json pose_json(const Pose& pose) {
  return {{"position", {pose.position.x(), pose.position.y(), pose.position.z()}},
          {"orientation", {pose.orientation.x(), pose.orientation.y(), pose.orientation.z(), pose.orientation.w()}}};
}

Pose read_pose_json(const nlohmann::ordered_json& json, const std::string& where) {
  const auto numbers = [&](const char* key, std::size_t count) {
    const bool ok = json.is_object() && json.contains(key) && json.at(key).is_array() && json.at(key).size() == count;
    if (ok) {
      for (const auto& value : json.at(key)) {
        if (!value.is_number() || !std::isfinite(value.get<double>())) {
          throw InvalidInputError(fmt::format("{}: pose entries must be finite numbers", where));
        }
      }
    } else {
      throw InvalidInputError(
          fmt::format("{}: a pose is {{\"position\": [x, y, z], \"orientation\": [qx, qy, qz, qw]}}", where));
    }
    return json.at(key);
  };
  const auto& position = numbers("position", 3);
  const auto& orientation = numbers("orientation", 4);
  Pose pose;
  pose.position = Eigen::Vector3d(position[0].get<double>(), position[1].get<double>(), position[2].get<double>());
  pose.orientation = Eigen::Quaterniond(orientation[3].get<double>(), orientation[0].get<double>(),
                                        orientation[1].get<double>(), orientation[2].get<double>());
  if (std::abs(pose.orientation.norm() - 1.0) > kUnitNormTolerance) {
    throw InvalidInputError(
        fmt::format("{}: the orientation is not a unit quaternion (norm {})", where, pose.orientation.norm()));
  }
  return pose;
}

}  // namespace showme
