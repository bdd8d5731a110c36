// CollisionWorld's state, shared by the files that implement it: the robot's shapes, the scene,
// the attached object, the pair lists, and the pool of per-query scratch sets. collision_world.cpp
// builds and changes it, collision_queries.cpp answers the collision and clearance queries,
// motion_certificate.cpp proves motions free. Private to the library.
#pragma once

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "collision_shapes.hpp"
#include "showme/planner/collision_world.hpp"

namespace showme::planner::detail {

struct LinkShape {
  std::size_t link{0};
  Kind kind{Kind::kBox};
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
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

  // Bound of the distance from a joint's axis of a shape's points, its link's origin `reach` from the axis.
  static double lever(double reach, const Eigen::Isometry3d& origin, Kind kind, const Eigen::Vector3d& size) {
    return reach < 0.0 ? 0.0 : reach + origin.translation().norm() + detail::bounding_radius(kind, size);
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
  // The pair's distance when both_capsules(pair), in closed form (no FCL object placed).
  [[nodiscard]] double capsule_distance(const Scratch& scratch, const ShapePair& pair) const {
    const LinkShape& a = shapes[pair.a];
    const LinkShape& b = shapes[pair.b];
    return detail::capsule_capsule_distance(scratch.transforms[pair.a], a.size[0], a.size[1],
                                            scratch.transforms[pair.b], b.size[0], b.size[1]);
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
  double clearance_within(Scratch& scratch, double cap, const std::vector<double>* ratios = nullptr,
                          double* isotropic = nullptr) const;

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
