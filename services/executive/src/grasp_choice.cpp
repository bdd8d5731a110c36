#include "showme/executive/grasp_choice.hpp"

#include <limits>

#include "showme/core/scene_object_geometry.hpp"

namespace showme::executive {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();
// A held object whose bottom is less than this (m) below its target's top rests on it.
constexpr double kOnTopTolerance = 0.005;

}  // namespace

std::optional<Pose> grasp_clear_of(const SceneObject& object, const std::vector<LaterContact>& later) {
  double nearest = std::numeric_limits<double>::infinity();
  std::optional<Pose> hand;
  for (const LaterContact& contact : later) {
    const Eigen::Isometry3d target = contact.target.pose.to_isometry();
    const double top = target.translation().z() + half_extent(contact.target, kUp);
    for (const Pose& relative : contact.object_in_target) {
      const Eigen::Isometry3d at = target * relative.to_isometry();
      SceneObject placed = object;
      placed.pose = Pose::from_isometry(at);
      const double bottom = at.translation().z() - half_extent(placed, kUp);
      const Eigen::Vector3d level(at.translation().x(), at.translation().y(), target.translation().z());
      if (bottom > top - kOnTopTolerance || outside_by(contact.target, level) <= 0.0) continue;
      Eigen::Vector3d towards = target.translation() - at.translation();
      towards.z() = 0.0;
      if (towards.norm() >= nearest) continue;
      nearest = towards.norm();
      // In the object's frame, which the grasp keeps until the release.
      const Eigen::Matrix3d to_object = at.linear().transpose();
      const Eigen::Vector3d z = -(to_object * kUp);
      Eigen::Vector3d x = to_object * towards.normalized();
      x = (x - x.dot(z) * z).normalized();
      Eigen::Matrix3d rotation;
      rotation.col(0) = x;
      rotation.col(1) = z.cross(x);
      rotation.col(2) = z;
      hand = Pose{Eigen::Vector3d::Zero(), Eigen::Quaterniond(rotation)};
    }
  }
  return hand;
}

}  // namespace showme::executive
