// Rigid transforms composed for the hot loops (link poses, shape placements). Private to the
// library.
#pragma once

#include <Eigen/Geometry>

namespace showme::planner::detail {

// a * b, written out. Eigen's Transform product is a template whose out-of-line instance a static
// link may take from any object file that uses it, built with whatever optimisation that one had;
// the collision checks run it millions of times per plan.
[[nodiscard]] inline Eigen::Isometry3d compose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::Matrix4d& x = a.matrix();
  const Eigen::Matrix4d& y = b.matrix();
  Eigen::Isometry3d out;
  Eigen::Matrix4d& z = out.matrix();
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 3; ++r) z(r, c) = x(r, 0) * y(0, c) + x(r, 1) * y(1, c) + x(r, 2) * y(2, c);
    z(3, c) = c == 3 ? 1.0 : 0.0;
  }
  for (int r = 0; r < 3; ++r) z(r, 3) += x(r, 3);
  return out;
}

}  // namespace showme::planner::detail
