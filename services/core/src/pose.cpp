#include "showme/core/pose.hpp"

namespace showme {

Pose Pose::from_isometry(const Eigen::Isometry3d& transform) {
  Pose pose;
  pose.position = transform.translation();
  pose.orientation = Eigen::Quaterniond(transform.rotation()).normalized();
  return pose;
}

Eigen::Isometry3d Pose::to_isometry() const {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = orientation.normalized().toRotationMatrix();
  transform.translation() = position;
  return transform;
}

Pose Pose::operator*(const Pose& child) const {
  Pose result;
  result.position = position + orientation * child.position;
  result.orientation = (orientation * child.orientation).normalized();
  return result;
}

Pose Pose::inverse() const {
  Pose result;
  result.orientation = orientation.conjugate();
  result.position = -(result.orientation * position);
  return result;
}

bool Pose::is_finite() const { return position.allFinite() && orientation.coeffs().allFinite(); }

}  // namespace showme
