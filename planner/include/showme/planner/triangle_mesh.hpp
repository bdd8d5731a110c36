// Triangle meshes for the robot's collision geometry: a URDF <mesh> is read from a Wavefront OBJ
// file and checked as its convex hull (Qhull), a solid that contains it, so that clearances and the
// motion certificate keep their meaning for the real links.
#pragma once

#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <vector>

namespace showme::planner {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // indices into vertices
};

// The `v` and `f` lines of an OBJ file (faces fanned into triangles; `/vt/vn` parts and negative,
// relative indices understood). InvalidInputError naming the file for an unreadable file, a
// malformed or non-finite vertex, a face index out of range or a file without faces.
[[nodiscard]] TriangleMesh read_obj(const std::filesystem::path& path);

// The convex hull of the points: its vertices (a subset of the points) and its triangles, turned
// so that (b - a) x (c - a) points outward. InvalidInputError when the points span no volume.
[[nodiscard]] TriangleMesh convex_hull(const std::vector<Eigen::Vector3d>& points);

// The signed distance from p to a convex hull's boundary, negative inside: exact inside (the
// deepest face plane), and outside a lower bound of the distance that is positive exactly when p is
// outside.
[[nodiscard]] double hull_plane_distance(const TriangleMesh& hull, const Eigen::Vector3d& p);

}  // namespace showme::planner
