// The collision shapes as the world checks them: tight axis-aligned boxes for the broad phase, FCL
// geometries and objects for the narrow phase, and the checks on the shapes a request gives.
// Private to the library.
#pragma once

#include <fcl/narrowphase/collision_object.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "showme/core/planning.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme::planner::detail {

using Kind = CollisionShape::Kind;

// An axis-aligned box, tested inline: FCL's AABB overlap is an out-of-line call, and the broad
// phase of one query runs a few hundred of them.
struct Box {
  Eigen::Vector3d lo{Eigen::Vector3d::Zero()};
  Eigen::Vector3d hi{Eigen::Vector3d::Zero()};
  [[nodiscard]] bool overlaps(const Box& other) const {
    return (lo.array() <= other.hi.array()).all() && (other.lo.array() <= hi.array()).all();
  }
  // The distance between the boxes (0 when they overlap): a lower bound of the shapes' distance.
  [[nodiscard]] double gap(const Box& other) const {
    return (other.lo - hi).cwiseMax(lo - other.hi).cwiseMax(0.0).norm();
  }
  void grow(const Box& other) {
    lo = lo.cwiseMin(other.lo);
    hi = hi.cwiseMax(other.hi);
  }
};

// The tight box of a shape at a pose, instead of FCL's bounding cube of the shape's bounding
// sphere (a long capsule's cube would overlap half the arm).
inline Box tight_box(const Eigen::Isometry3d& pose, Kind kind, const Eigen::Vector3d& size) {
  const Eigen::Matrix3d& r = pose.linear();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (kind) {
    case Kind::kBox:
      half = r.cwiseAbs() * (0.5 * size);
      break;
    case Kind::kSphere:
      half = Eigen::Vector3d::Constant(size[0]);
      break;
    case Kind::kCapsule:
      half = r.col(2).cwiseAbs() * (0.5 * size[1]) + Eigen::Vector3d::Constant(size[0]);
      break;
    case Kind::kCylinder: {
      const Eigen::Vector3d axis = r.col(2);
      for (int i = 0; i < 3; ++i) {
        half[i] = std::abs(axis[i]) * 0.5 * size[1] + size[0] * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
      }
      break;
    }
    case Kind::kConvex:
      // size: the half extents of the hull's box about the shape frame's origin (see LocalBox).
      half = r.cwiseAbs() * size;
      break;
  }
  const Eigen::Vector3d centre = pose.translation();
  return {centre - half, centre + half};
}

// A collision object placed with the tight box as its AABB (what the dynamic AABB tree and the
// narrow phase read).
class BoundedObject : public fcl::CollisionObjectd {
 public:
  using fcl::CollisionObjectd::CollisionObjectd;
  void place(const Eigen::Isometry3d& pose, const Box& box) {
    setTransform(pose);
    aabb = fcl::AABBd(box.lo, box.hi);
  }
  void place(const Eigen::Isometry3d& pose, Kind kind, const Eigen::Vector3d& size) {
    place(pose, tight_box(pose, kind, size));
  }
};

// A lower bound, within 1e-5 m, of the distance between a capsule (radius, length along its z
// axis) and a box (full sizes): FCL takes this pair through GJK, the certificate's costliest
// query. The distance from the box of a point moving along the capsule's segment is convex and
// (segment length)-Lipschitz in the segment parameter, so a golden-section search brackets its
// minimum and the bracket's width bounds what the search may have missed.
[[nodiscard]] double capsule_box_distance(const Eigen::Isometry3d& capsule, double radius, double length,
                                          const Eigen::Isometry3d& box, const Eigen::Vector3d& size);

// The distance between two capsules (radius, length along their z axes), negative when they
// overlap: the closest points of their segments in closed form, where FCL's call costs several
// times as much for the robot's self pairs, most of which sit close together at every state.
[[nodiscard]] double capsule_capsule_distance(const Eigen::Isometry3d& a, double radius_a, double length_a,
                                              const Eigen::Isometry3d& b, double radius_b, double length_b);

// True when a separating axis shows the capsule's box (its segment grown by the radius) apart
// from the box: then the capsule cannot touch it. False says nothing. A few dozen flops, where
// FCL's narrow phase costs several times as much for the pairs whose axis-aligned boxes overlap.
[[nodiscard]] bool capsule_box_apart(const Eigen::Isometry3d& capsule, double radius, double length,
                                     const Eigen::Isometry3d& box, const Eigen::Vector3d& size);

// The largest distance of a point of the shape from its frame's origin (not for kConvex: its
// vertices tell, see RobotShape).
[[nodiscard]] double bounding_radius(Kind kind, const Eigen::Vector3d& size);

[[nodiscard]] std::shared_ptr<fcl::CollisionGeometryd> make_geometry(Kind kind, const Eigen::Vector3d& size);

// A capsule (radius, length along its frame's z) placed in some frame.
struct Capsule {
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};
  double radius{0.0};
  double length{0.0};
};

// A capsule that contains every point: over the points' principal axes and the frame's axes, and
// radii from the smallest enclosing one up, the one of least volume.
[[nodiscard]] Capsule bounding_capsule(const std::vector<Eigen::Vector3d>& points);

// Capsules around the convex hull: one around all of it, then, for a hull longer than kBoundSlab,
// one around each slab of it cut across its longest principal axis (about kBoundSlab long, at
// most four), whose union contains it too. Their distances bound the
// hull's from below in closed form, where FCL's GJK on the hull costs several microseconds; one
// capsule around a long link stands out too far to settle the pairs that are always near (the
// forearm and the wrist).
[[nodiscard]] std::vector<Capsule> bounding_capsules(const TriangleMesh& hull);
inline constexpr double kBoundSlab = 0.08;  // m

// A convex hull as the narrow phase's own tests read it: its vertices and its distinct face planes
// (n . x <= offset inside), in the shape frame.
struct ConvexPlanes {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xd normals;
  Eigen::VectorXd offsets;
};

// A lower bound of the distance between a hull and a box (full sizes), 0 when none shows: the
// largest of the gap between the box and the hull's box in the box's frame and the gaps along the
// hull's face normals (separating axes without the edge pairs). -1 when a vertex of the hull lies
// inside the box: they intersect. A few hundred flops, where FCL's GJK costs several microseconds.
// Returns as soon as a gap above `enough` shows (a collision check needs no more than some gap).
[[nodiscard]] double convex_box_gap(const ConvexPlanes& hull, const Eigen::Isometry3d& pose,
                                    const Eigen::Isometry3d& box, const Eigen::Vector3d& size,
                                    double enough = std::numeric_limits<double>::infinity());

// A robot shape as the world checks it: a primitive as the URDF gives it, or a mesh's convex hull,
// with its FCL geometry, the capsule that bounds it (the shape itself for a capsule) and how far
// its points reach from the link frame's origin (for the motion bound's levers).
struct RobotShape {
  Kind kind{Kind::kBox};
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};            // kConvex: the hull's half extents about the origin
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  // link frame -> shape frame
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  // Shape frame -> bounding capsule frames (a capsule: itself). With more than one, the first
  // holds the whole shape and the others its slabs (see bounding_capsules).
  std::vector<Capsule> bounds;
  double extent{0.0};                          // m: the farthest point from the link frame's origin
  std::shared_ptr<const ConvexPlanes> planes;  // kConvex: the hull's vertices and planes
};

// The world's form of a link's shape. A hull is recentred on its box's centre (the shape frame
// moves there), so that its tight box is its box turned.
[[nodiscard]] RobotShape robot_shape(const CollisionShape& shape);

// Whether the two placed objects intersect (FCL's narrow phase).
[[nodiscard]] bool touching(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b);

// The distance between two shapes, minus the penetration depth when they intersect. The unsigned
// query first: exact for the pairs FCL solves in closed form (sphere-box, sphere-capsule, ...),
// where the signed one goes through GJK/EPA (1e-4 m off); it answers -1 for intersecting pairs.
[[nodiscard]] double signed_distance(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b);

[[nodiscard]] Kind shape_kind(ShapeType type);

// Checked and normalized copy of a scene or attached object: InvalidInputError naming `what` for
// an empty name, a dimension that is not a positive finite number or a non-finite pose.
[[nodiscard]] SceneObject validated(const SceneObject& object, const char* what);

// The object's dimensions as a shape size (box: dx dy dz; cylinder: radius, length; sphere: radius).
[[nodiscard]] Eigen::Vector3d shape_size(const SceneObject& object);

}  // namespace showme::planner::detail
