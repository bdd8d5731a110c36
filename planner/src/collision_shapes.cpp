#include "detail/collision_shapes.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <fmt/format.h>

#include "showme/core/error.hpp"

namespace showme::planner::detail {

double capsule_box_distance(const Eigen::Isometry3d& capsule, double radius, double length,
                            const Eigen::Isometry3d& box, const Eigen::Vector3d& size) {
  const Eigen::Isometry3d to_box = box.inverse() * capsule;
  const Eigen::Vector3d p0 = to_box * Eigen::Vector3d(0.0, 0.0, -0.5 * length);
  const Eigen::Vector3d p1 = to_box * Eigen::Vector3d(0.0, 0.0, 0.5 * length);
  const Eigen::Vector3d half = 0.5 * size;
  const auto outside = [&](double t) {
    const Eigen::Vector3d q = p0 + t * (p1 - p0);
    return (q - q.cwiseMax(-half).cwiseMin(half)).norm();
  };
  constexpr double kRatio = 0.6180339887498949;
  double a = 0.0;
  double b = 1.0;
  double x1 = b - kRatio * (b - a);
  double x2 = a + kRatio * (b - a);
  double f1 = outside(x1);
  double f2 = outside(x2);
  while ((b - a) * length > 1e-7) {
    if (f1 <= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - kRatio * (b - a);
      f1 = outside(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + kRatio * (b - a);
      f2 = outside(x2);
    }
  }
  const double best = std::min({f1, f2, outside(0.0), outside(1.0)});
  return best - (b - a) * length - radius;
}

double capsule_capsule_distance(const Eigen::Isometry3d& a, double radius_a, double length_a,
                                const Eigen::Isometry3d& b, double radius_b, double length_b) {
  // Closest points of segments p1 + s d1 and p2 + t d2, s and t in [0, 1] (Ericson, Real-Time
  // Collision Detection, 5.1.9).
  const Eigen::Vector3d d1 = a.linear().col(2) * length_a;
  const Eigen::Vector3d d2 = b.linear().col(2) * length_b;
  const Eigen::Vector3d p1 = a.translation() - 0.5 * d1;
  const Eigen::Vector3d p2 = b.translation() - 0.5 * d2;
  const Eigen::Vector3d r = p1 - p2;
  const double aa = d1.squaredNorm();
  const double ee = d2.squaredNorm();
  const double f = d2.dot(r);
  constexpr double kEpsilon = 1e-18;
  double s = 0.0;
  double t = 0.0;
  if (aa <= kEpsilon && ee <= kEpsilon) {
    // Both degenerate: two spheres.
  } else if (aa <= kEpsilon) {
    t = std::clamp(f / ee, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (ee <= kEpsilon) {
      s = std::clamp(-c / aa, 0.0, 1.0);
    } else {
      const double bb = d1.dot(d2);
      const double denominator = aa * ee - bb * bb;
      s = denominator > 0.0 ? std::clamp((bb * f - c * ee) / denominator, 0.0, 1.0) : 0.0;
      t = (bb * s + f) / ee;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / aa, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((bb - c) / aa, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm() - radius_a - radius_b;
}

bool capsule_box_apart(const Eigen::Isometry3d& capsule, double radius, double length, const Eigen::Isometry3d& box,
                       const Eigen::Vector3d& size) {
  // Separating axis test of two oriented boxes (Gottschalk, Lin and Manocha's OBBTree): the
  // capsule's in box b's frame, the 15 axes of the faces and the edges' cross products.
  const Eigen::Vector3d a_half(radius, radius, 0.5 * length + radius);
  const Eigen::Vector3d b_half = 0.5 * size;
  const Eigen::Matrix3d r = box.linear().transpose() * capsule.linear();  // a's axes in b's frame
  const Eigen::Vector3d t = box.linear().transpose() * (capsule.translation() - box.translation());
  // A little slack against rounding: "apart" only with a clear gap.
  constexpr double kSlack = 1e-9;
  const Eigen::Matrix3d abs_r = r.cwiseAbs().array() + 1e-12;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(t[i]) > b_half[i] + abs_r.row(i).dot(a_half) + kSlack) return true;
  }
  for (int j = 0; j < 3; ++j) {
    if (std::abs(r.col(j).dot(t)) > a_half[j] + abs_r.col(j).dot(b_half) + kSlack) return true;
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3;
    const int i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3;
      const int j2 = (j + 2) % 3;
      const double distance = std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j));
      const double extent =
          b_half[i1] * abs_r(i2, j) + b_half[i2] * abs_r(i1, j) + a_half[j1] * abs_r(i, j2) + a_half[j2] * abs_r(i, j1);
      if (distance > extent + kSlack) return true;
    }
  }
  return false;
}

double bounding_radius(Kind kind, const Eigen::Vector3d& size) {
  switch (kind) {
    case Kind::kBox:
      return 0.5 * size.norm();
    case Kind::kSphere:
      return size[0];
    case Kind::kCapsule:
      return size[0] + 0.5 * size[1];
    case Kind::kCylinder:
      return std::hypot(size[0], 0.5 * size[1]);
  }
  return 0.0;
}

std::shared_ptr<fcl::CollisionGeometryd> make_geometry(Kind kind, const Eigen::Vector3d& size) {
  switch (kind) {
    case Kind::kBox:
      return std::make_shared<fcl::Boxd>(size[0], size[1], size[2]);
    case Kind::kSphere:
      return std::make_shared<fcl::Sphered>(size[0]);
    case Kind::kCapsule:
      return std::make_shared<fcl::Capsuled>(size[0], size[1]);
    case Kind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(size[0], size[1]);
  }
  return nullptr;
}

bool touching(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  const fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

double signed_distance(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  const double distance = fcl::distance(&a, &b, request, result);
  if (distance > 0.0) return distance;
  request.enable_signed_distance = true;
  fcl::DistanceResultd depth;
  return std::min(0.0, fcl::distance(&a, &b, request, depth));
}

Kind shape_kind(ShapeType type) {
  switch (type) {
    case ShapeType::kBox:
      return Kind::kBox;
    case ShapeType::kCylinder:
      return Kind::kCylinder;
    case ShapeType::kSphere:
      return Kind::kSphere;
  }
  return Kind::kBox;
}

SceneObject validated(const SceneObject& object, const char* what) {
  if (object.name.empty()) throw InvalidInputError(fmt::format("{} without a name", what));
  const std::size_t used = object.shape == ShapeType::kBox ? 3 : object.shape == ShapeType::kCylinder ? 2 : 1;
  for (std::size_t i = 0; i < used; ++i) {
    if (!std::isfinite(object.dimensions[i]) || object.dimensions[i] <= 0.0) {
      throw InvalidInputError(fmt::format("{} '{}': dimension {} is {}, not a positive number of metres", what,
                                          object.name, i, object.dimensions[i]));
    }
  }
  if (!object.pose.is_finite() || object.pose.orientation.norm() < 1e-9) {
    throw InvalidInputError(
        fmt::format("{} '{}': the pose is not finite or its quaternion is zero", what, object.name));
  }
  SceneObject copy = object;
  copy.pose.orientation.normalize();
  return copy;
}

Eigen::Vector3d shape_size(const SceneObject& object) {
  switch (object.shape) {
    case ShapeType::kBox:
      return {object.dimensions[0], object.dimensions[1], object.dimensions[2]};
    case ShapeType::kCylinder:
      return {object.dimensions[0], object.dimensions[1], 0.0};
    case ShapeType::kSphere:
      return {object.dimensions[0], 0.0, 0.0};
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace showme::planner::detail
