// Rigid poses as every showme component uses them: a position in metres and a unit quaternion,
// in the frame the owner states (camera/table for perception, robot base for planning).
#pragma once

#include <Eigen/Geometry>

namespace showme {

struct Pose {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};

  [[nodiscard]] static Pose from_isometry(const Eigen::Isometry3d& transform);
  [[nodiscard]] Eigen::Isometry3d to_isometry() const;
  // This pose composed with `child` (child expressed in this pose's frame).
  [[nodiscard]] Pose operator*(const Pose& child) const;
  [[nodiscard]] Pose inverse() const;
  [[nodiscard]] bool is_finite() const;

  // Exact comparison of all seven numbers (what a transport round trip must preserve).
  friend bool operator==(const Pose& a, const Pose& b) {
    return a.position == b.position && a.orientation.coeffs() == b.orientation.coeffs();
  }
};

}  // namespace showme
