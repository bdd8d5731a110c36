// CollisionWorld's state, shared by the files that implement it: the robot's shapes, the scene,
// the attached object, the pair lists, and the pool of per-query scratch sets. collision_world.cpp
// builds and changes it, collision_queries.cpp answers the collision and clearance queries,
// motion_certificate.cpp proves motions free. Private to the library.
#pragma once

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "collision_shapes.hpp"
#include "rigid_transform.hpp"
#include "showme/planner/collision_world.hpp"

namespace showme::planner::detail {

struct LinkShape : RobotShape {
  std::size_t link{0};
};

struct ShapePair {
  std::size_t a{0};
  std::size_t b{0};
};

struct SceneEntry {
  SceneObject object;
  Kind kind{Kind::kBox};
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};
  Box box;
  std::unique_ptr<BoundedObject> fcl_object;
  std::vector<char> allowed_with;  // per body: every link, then the attached object
};

// The per-query state of the robot and the attached object, one set per concurrent caller. The
// FCL objects are placed only when a pair reaches the narrow phase: most states of a plan are
// settled by the boxes alone.
struct Scratch {
  std::vector<std::unique_ptr<BoundedObject>> shapes;
  std::unique_ptr<BoundedObject> attached;
  std::vector<Eigen::Isometry3d> poses;       // per link
  std::vector<Eigen::Isometry3d> transforms;  // per body: every shape, then the attached object
  std::vector<Eigen::Isometry3d> bounds;      // every shape's bounding capsules' poses (see bound_offset)
  std::vector<char> bounds_placed;            // per shape: its capsules are at their poses in bounds
  std::vector<Box> boxes;                     // per body
  std::vector<char> placed;                   // per body: its FCL object is at transforms[body]
  std::vector<const SceneEntry*> candidates;  // scene objects near the robot
  std::vector<double> pair_ratios;            // per self pair, along a certified segment: see clearance_within
  std::unique_ptr<BoundedObject> probe;       // the robot's box, for the scene's AABB tree
};

// Scenes up to this size are scanned box by box; the AABB tree pays off above it.
inline constexpr std::size_t kTreeThreshold = 16;
// Distances from FCL's GJK are trusted to this much (m): a clearance is reported this much smaller.
inline constexpr double kDistanceTolerance = 1e-4;
// Certified motions: clearances are measured up to this (m; farther pairs are not queried), a
// step is at least this long in motion bound before bisection, and bisected at most this often.
inline constexpr double kCertificateCap = 0.03;
inline constexpr double kMinCertificateStep = 0.002;
inline constexpr int kMaxBisections = 14;
// The certificate's clearances may be this share of the exact ones (see clearance_within): shorter
// steps, each without most of FCL's distance queries.
inline constexpr double kCertificateBoundShare = 0.5;

}  // namespace showme::planner::detail

namespace showme::planner {

struct CollisionWorld::Impl {
  using Box = detail::Box;
  using BoundedObject = detail::BoundedObject;
  using Kind = detail::Kind;
  using LinkShape = detail::LinkShape;
  using SceneEntry = detail::SceneEntry;
  using Scratch = detail::Scratch;
  using ShapePair = detail::ShapePair;

  RobotModel model;
  CollisionWorldOptions options;
  std::vector<std::string> link_names;
  std::vector<LinkShape> shapes;
  std::vector<std::vector<std::size_t>> shapes_of_link;
  std::optional<std::size_t> tip_link;  // index of the tip in links(), when it is one of them
  std::size_t attached_body{0};         // body index of the attached object: links().size()

  AllowedCollisions exclusions;
  AllowedCollisions allowed;
  std::set<std::string> attached_contacts;

  std::vector<std::unique_ptr<SceneEntry>> scene;
  fcl::DynamicAABBTreeCollisionManagerd manager;

  std::optional<SceneObject> attached;
  std::shared_ptr<fcl::CollisionGeometryd> attached_geometry;
  Kind attached_kind{Kind::kBox};
  Eigen::Vector3d attached_size{Eigen::Vector3d::Zero()};
  Eigen::Isometry3d attached_origin{Eigen::Isometry3d::Identity()};

  std::vector<std::size_t> bound_offset;  // per shape and one past the last: its first capsule in Scratch::bounds

  std::vector<ShapePair> self_pairs;
  // Per self pair, per joint: the lever of the pair's relative motion (only the joints that move
  // one of its links and not the other move one shape relative to the other), at most levers[j].
  std::vector<std::vector<double>> self_pair_levers;
  std::vector<std::size_t> attached_vs_shapes;  // robot shapes the attached object is checked against
  std::vector<std::size_t> scene_order;  // bodies against the scene: attached object, then the shapes from the tip back
  std::vector<double> shape_levers;      // per joint, bound over the shapes: see refresh()
  std::vector<double> levers;            // per joint, the shapes' and the attached object's

  mutable std::mutex pool_mutex;
  mutable std::vector<std::unique_ptr<Scratch>> pool;

  // --- building and changing the world (collision_world.cpp) ---------------------------------

  Impl(RobotModel robot, CollisionWorldOptions world_options);

  // Bound of the distance from a joint's axis of a shape's points, its link's origin `reach` from
  // the axis and its points `extent` from that origin.
  static double lever(double reach, double extent) { return reach < 0.0 ? 0.0 : reach + extent; }
  static double lever(double reach, const Eigen::Isometry3d& origin, Kind kind, const Eigen::Vector3d& size) {
    return lever(reach, origin.translation().norm() + detail::bounding_radius(kind, size));
  }

  void find_tip();

  [[nodiscard]] bool is_link(const std::string& name) const {
    return std::find(link_names.begin(), link_names.end(), name) != link_names.end();
  }

  // Rebuilds the pair lists and the scene objects' allowed masks after any change of the allowed
  // pairs, the scene or the attached object. Drops the scratch pool (its attached object may be stale).
  void refresh();
  void rebuild_manager();
  [[nodiscard]] std::unique_ptr<SceneEntry> make_entry(const SceneObject& object) const;

  // A scratch set from the pool, or a new one; release() gives it back.
  [[nodiscard]] std::unique_ptr<Scratch> acquire() const;
  void release(std::unique_ptr<Scratch> scratch) const;

  // A scratch set taken from the pool and given back when the lease ends, even on throw.
  struct ScratchLease {
    const Impl& impl;
    std::unique_ptr<Scratch> scratch;
    ~ScratchLease() { impl.release(std::move(scratch)); }
  };

  // --- queries (collision_queries.cpp) -------------------------------------------------------

  [[nodiscard]] std::size_t body_count() const { return shapes.size() + (attached ? 1 : 0); }

  // Poses and boxes of every body; the FCL objects wait for the narrow phase (fcl_body).
  void place(Scratch& scratch, const Eigen::VectorXd& q, double gripper_width) const;

  // Body b's FCL object at its pose (b == shapes.size(): the attached object).
  const BoundedObject& fcl_body(Scratch& scratch, std::size_t b) const {
    BoundedObject& object = b == shapes.size() ? *scratch.attached : *scratch.shapes[b];
    if (scratch.placed[b] == 0) {
      object.place(scratch.transforms[b], scratch.boxes[b]);
      scratch.placed[b] = 1;
    }
    return object;
  }

  [[nodiscard]] bool both_capsules(const ShapePair& pair) const {
    return shapes[pair.a].kind == Kind::kCapsule && shapes[pair.b].kind == Kind::kCapsule;
  }
  [[nodiscard]] bool both_bounded(const ShapePair& pair) const {
    return !shapes[pair.a].bounds.empty() && !shapes[pair.b].bounds.empty();
  }
  // Shape s's bounding capsules placed at the scratch's state (on first use: most states of a plan
  // are settled by the boxes alone).
  const Eigen::Isometry3d* bound_poses(Scratch& scratch, std::size_t s) const {
    Eigen::Isometry3d* poses = scratch.bounds.data() + bound_offset[s];
    if (scratch.bounds_placed[s] == 0) {
      const auto& capsules = shapes[s].bounds;
      for (std::size_t i = 0; i < capsules.size(); ++i)
        poses[i] = detail::compose(scratch.transforms[s], capsules[i].origin);
      scratch.bounds_placed[s] = 1;
    }
    return poses;
  }
  // A lower bound in closed form of the pair's distance when both_bounded(pair) (the pair's own
  // when both_capsules(pair)): the whole capsules' distance, and once that is below `enough`, the
  // slabs' too (the larger of the two bounds).
  [[nodiscard]] double capsule_distance(Scratch& scratch, const ShapePair& pair,
                                        double enough = std::numeric_limits<double>::infinity()) const {
    const Eigen::Isometry3d* pa = bound_poses(scratch, pair.a);
    const Eigen::Isometry3d* pb = bound_poses(scratch, pair.b);
    const auto& ca = shapes[pair.a].bounds;
    const auto& cb = shapes[pair.b].bounds;
    const double whole =
        detail::capsule_capsule_distance(pa[0], ca[0].radius, ca[0].length, pb[0], cb[0].radius, cb[0].length);
    if (whole >= enough || (ca.size() == 1 && cb.size() == 1)) return whole;
    double slabs = std::numeric_limits<double>::infinity();
    for (std::size_t i = ca.size() > 1 ? 1 : 0; i < ca.size(); ++i)
      for (std::size_t j = cb.size() > 1 ? 1 : 0; j < cb.size(); ++j)
        slabs = std::min(slabs, detail::capsule_capsule_distance(pa[i], ca[i].radius, ca[i].length, pb[j], cb[j].radius,
                                                                 cb[j].length));
    return std::max(whole, slabs);
  }
  // The same from shape s's bounding capsules to a box scene object, and whether separating axes
  // show the whole capsule, or every slab's, apart from it.
  [[nodiscard]] double bound_box_distance(Scratch& scratch, std::size_t s, const SceneEntry& box,
                                          double enough = std::numeric_limits<double>::infinity()) const {
    const Eigen::Isometry3d* poses = bound_poses(scratch, s);
    const auto& capsules = shapes[s].bounds;
    const double whole =
        detail::capsule_box_distance(poses[0], capsules[0].radius, capsules[0].length, box.pose, box.size);
    if (whole >= enough || capsules.size() == 1) return whole;
    double slabs = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < capsules.size(); ++i)
      slabs = std::min(
          slabs, detail::capsule_box_distance(poses[i], capsules[i].radius, capsules[i].length, box.pose, box.size));
    return std::max(whole, slabs);
  }
  [[nodiscard]] bool bound_box_apart(Scratch& scratch, std::size_t s, const SceneEntry& box) const {
    const Eigen::Isometry3d* poses = bound_poses(scratch, s);
    const auto& capsules = shapes[s].bounds;
    if (detail::capsule_box_apart(poses[0], capsules[0].radius, capsules[0].length, box.pose, box.size)) return true;
    if (capsules.size() == 1) return false;
    for (std::size_t i = 1; i < capsules.size(); ++i)
      if (!detail::capsule_box_apart(poses[i], capsules[i].radius, capsules[i].length, box.pose, box.size))
        return false;
    return true;
  }

  [[nodiscard]] CollidingPair shape_pair_names(const ShapePair& pair) const {
    return {link_names[shapes[pair.a].link], link_names[shapes[pair.b].link]};
  }

  [[nodiscard]] std::size_t body_owner(std::size_t b) const {
    return b == shapes.size() ? attached_body : shapes[b].link;
  }
  [[nodiscard]] const std::string& body_name(std::size_t b) const {
    return b == shapes.size() ? attached->name : link_names[shapes[b].link];
  }

  // The scene objects whose boxes come within `margin` of the robot's box (all of a small scene).
  void gather_candidates(Scratch& scratch, double margin) const;

  // Collisions in the order self, attached vs arm, robot vs scene (the attached object and the
  // links farthest along the chain first: they are the likeliest to touch). Stops at the first
  // unless `all` is given.
  std::optional<CollidingPair> collide(Scratch& scratch, std::vector<CollidingPair>* all) const;

  double clearance(Scratch& scratch) const;

  // min(cap, the smallest distance of a checked pair) less kDistanceTolerance; 0 or less when a
  // pair touches or comes within the tolerance. Only pairs whose boxes come within the running
  // minimum reach FCL's distance query.
  //
  // With `ratios` (per self pair, in [0, 1]: the pair's relative motion bound over motion_bound
  // along one straight segment), a self pair's distance counts divided by its ratio: along that
  // segment the pair's shapes close in at that fraction of motion_bound, so a state whose
  // motion_bound from here stays below the result is free. `isotropic` then receives the plain
  // clearance, valid in every direction.
  //
  // With a `lower_bound_share` below 1, a pair's lower bound in closed form (its bounding capsules,
  // a hull's separating planes against a box) stands for its distance when it leaves the result at
  // least that share of what the exact distance would: FCL is asked only for the pairs whose bound
  // is below it. The result is then at least that share of the exact one, and still never above it.
  double clearance_within(Scratch& scratch, double cap, const std::vector<double>* ratios = nullptr,
                          double* isotropic = nullptr, double lower_bound_share = 1.0) const;

  // scratch.pair_ratios for the straight motion along `step`.
  void set_pair_ratios(Scratch& scratch, const Eigen::VectorXd& step) const;

  // Runs `body` with a scratch set taken from the pool and given back afterwards, even on throw.
  template <typename Body>
  auto with_scratch(const Eigen::VectorXd& q, double gripper_width, Body&& body) const {
    ScratchLease lease{*this, acquire()};
    place(*lease.scratch, q, gripper_width);
    return body(*lease.scratch);
  }

  // The width a query was given, or the hand fully open.
  [[nodiscard]] double width(std::optional<double> gripper_width) const {
    return gripper_width.value_or(model.hand().max_opening());
  }

  // --- the motion certificate (motion_certificate.cpp) --------------------------------------

  // An upper bound of how far any point of any body moves, relative to the base or to any other
  // link, between the configurations a and b (the levers weighted L1 norm of b - a).
  [[nodiscard]] double motion_bound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

  // Every state along the waypoint path within the limits and free.
  bool path_free(const std::vector<Eigen::VectorXd>& path, double gripper_width) const;

  template <typename Clear>
  bool covered(const Eigen::VectorXd& p, double cp, const Eigen::VectorXd& x, double cx, int depth, Clear& clear) const;
  template <typename Clear>
  bool walk(Eigen::VectorXd p, double cp, const Eigen::VectorXd& b, double cb, Clear& clear) const;
};

}  // namespace showme::planner
