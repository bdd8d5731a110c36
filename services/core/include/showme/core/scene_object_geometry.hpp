// The geometry of a scene object (box, cylinder, sphere) that the planner and the simulated world
// both reason with: how far it reaches in a direction, and how far a point is outside it.
#pragma once

#include <Eigen/Core>

#include "showme/core/planning.hpp"

namespace showme {

// Half the object's extent along the unit direction d (base frame): its support function.
[[nodiscard]] double half_extent(const SceneObject& object, const Eigen::Vector3d& d);

// How far (m) the point p (base frame) is outside the object's shape; 0 inside.
[[nodiscard]] double outside_by(const SceneObject& object, const Eigen::Vector3d& p);

}  // namespace showme
