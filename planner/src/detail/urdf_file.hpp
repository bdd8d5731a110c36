// A URDF file read by urdfdom, with urdfdom's own complaints in the error: one reader for the
// robot model and the workcell export.
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <filesystem>

namespace showme::planner::detail {

// Throws InvalidInputError naming the file when it cannot be read or urdfdom rejects it.
[[nodiscard]] urdf::ModelInterfaceSharedPtr parse_urdf(const std::filesystem::path& path);

}  // namespace showme::planner::detail
