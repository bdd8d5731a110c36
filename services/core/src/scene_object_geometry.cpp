#include "showme/core/scene_object_geometry.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace showme {

// Half the object's extent along the unit direction d (base frame): its support function.
double half_extent(const SceneObject& object, const Eigen::Vector3d& d) {
  const Eigen::Vector3d local = object.pose.orientation.normalized().conjugate() * d;
  const auto& size = object.dimensions;
  switch (object.shape) {
    case ShapeType::kBox:
      return 0.5 * (std::abs(local.x()) * size[0] + std::abs(local.y()) * size[1] + std::abs(local.z()) * size[2]);
    case ShapeType::kCylinder: {
      const double axial = std::min(1.0, std::abs(local.z()));
      return size[0] * std::sqrt(1.0 - axial * axial) + 0.5 * size[1] * axial;
    }
    case ShapeType::kSphere:
      return size[0];
  }
  return 0.0;
}

// How far (m) the point p (base frame) is outside the object's shape; 0 inside.
double outside_by(const SceneObject& object, const Eigen::Vector3d& p) {
  const Eigen::Vector3d local = object.pose.to_isometry().inverse() * p;
  const auto& size = object.dimensions;
  switch (object.shape) {
    case ShapeType::kBox:
      return (local.cwiseAbs() - 0.5 * Eigen::Vector3d(size[0], size[1], size[2])).cwiseMax(0.0).norm();
    case ShapeType::kCylinder:
      return Eigen::Vector2d(std::max(0.0, local.head<2>().norm() - size[0]),
                             std::max(0.0, std::abs(local.z()) - 0.5 * size[1]))
          .norm();
    case ShapeType::kSphere:
      return std::max(0.0, local.norm() - size[0]);
  }
  return 0.0;
}

}  // namespace showme
