// A URDF file read by urdfdom, with urdfdom's own complaints in the error, and its collision
// elements as the planner's shapes: one reader for the robot model and the workcell export.
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <filesystem>
#include <string>

#include "showme/planner/robot_model.hpp"

namespace showme::planner::detail {

// Throws InvalidInputError naming the file when it cannot be read or urdfdom rejects it.
[[nodiscard]] urdf::ModelInterfaceSharedPtr parse_urdf(const std::filesystem::path& path);

// One <collision> of `link_name` in the URDF at `path` (a <mesh> resolved from the URDF's folder
// and read as its convex hull). Throws InvalidInputError naming the file and the link for a mesh
// that cannot be found or read, a non-positive scale, or a geometry of unknown type.
[[nodiscard]] CollisionShape read_collision_shape(const urdf::Collision& collision, const std::filesystem::path& path,
                                                  const std::string& link_name);

}  // namespace showme::planner::detail
