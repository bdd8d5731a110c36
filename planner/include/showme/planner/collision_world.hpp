// Collision checking for the planner with FCL: the arm's link shapes against each other, against
// the scene's objects (broad phase over a dynamic AABB tree) and an object held in the hand. One
// in_collision call per planner state, so the query path does not allocate. Clearances and the
// bound on how far the robot moves per joint step prove whole motions free (motion_free).
#pragma once

#include <Eigen/Core>

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/planning.hpp"
#include "showme/planner/allowed_collisions.hpp"
#include "showme/planner/robot_model.hpp"
#include "showme/planner/self_collision_model.hpp"

namespace showme::planner {

// The two bodies of a collision, by name (a link, a scene object or the attached object).
struct CollidingPair {
  std::string first;
  std::string second;
  friend bool operator==(const CollidingPair&, const CollidingPair&) = default;
};

struct CollisionWorldOptions {
  // The self-collision pairs never checked. Unset: the SelfCollisionModel the world is built with.
  // A MotionBenchMaker/MoveIt allowed collision matrix may be given here instead, or added with
  // CollisionWorld::allow().
  std::optional<std::vector<NamePair>> self_collision_exclusions;
  // The links an attached object may touch (it is not checked against them). Names the model
  // lacks are ignored, so another arm may keep the Panda's default.
  std::vector<std::string> end_effector_links{"panda_hand", "panda_leftfinger", "panda_rightfinger"};
};

// The robot, the scene objects (poses in the base frame) and at most one attached object (pose in
// the tool frame, the model's tip). The const queries are safe to call from several threads at
// once (each call takes a scratch set of FCL objects from a small pool); the mutators must not
// run concurrently with queries or with each other. A query's gripper_width is the finger
// opening (m), each finger at half of it; unset: fully open (RobotModel::hand().max_opening()).
class CollisionWorld {
 public:
  // The self-collision pairs from `self_collision` (unless the options give them). Throws
  // InvalidInputError when `self_collision` was sampled for another robot model.
  CollisionWorld(RobotModel model, const SelfCollisionModel& self_collision, CollisionWorldOptions options = {});
  // The options must give the self-collision pairs (InvalidInputError otherwise).
  CollisionWorld(RobotModel model, CollisionWorldOptions options);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  [[nodiscard]] const RobotModel& model() const;

  // Scene objects. Throws InvalidInputError for an empty, duplicate or link's name, a dimension
  // that is not a positive finite number, or a non-finite pose (a quaternion is normalized).
  void set_objects(const std::vector<SceneObject>& objects);
  void add_object(const SceneObject& object);
  // Throws InvalidInputError for a name the scene does not have.
  void remove_object(const std::string& name);
  void clear_objects();
  [[nodiscard]] std::vector<SceneObject> objects() const;
  [[nodiscard]] bool has_object(const std::string& name) const;

  // The object held in the hand, its pose in the tip frame: checked against the scene and the
  // arm's links other than the end-effector links. Replaces any attached object.
  void attach(const SceneObject& object);
  void detach();
  [[nodiscard]] const std::optional<SceneObject>& attached() const;

  // Allowed pairs: links, objects and the attached object by name.
  void allow(const std::string& a, const std::string& b);
  void allow(const std::vector<NamePair>& pairs);
  void disallow(const std::string& a, const std::string& b);
  // The attached object, whatever its name, may touch this scene object (the support it is picked
  // from or placed on). Kept until clear_attached_contacts().
  void allow_attached_contact(const std::string& object);
  void clear_attached_contacts();
  [[nodiscard]] const AllowedCollisions& allowed() const;
  // The link pairs not checked for self-collision (from the options or the SelfCollisionModel).
  [[nodiscard]] const AllowedCollisions& self_collision_exclusions() const;
  // How many link-shape pairs a query tests for self-collision.
  [[nodiscard]] std::size_t checked_self_pairs() const;

  // q has model().dof() entries (else InvalidInputError).
  [[nodiscard]] bool in_collision(const Eigen::VectorXd& q, std::optional<double> gripper_width = std::nullopt) const;
  // The first colliding pair found (self, attached, then scene), none when free.
  [[nodiscard]] std::optional<CollidingPair> first_collision(const Eigen::VectorXd& q,
                                                             std::optional<double> gripper_width = std::nullopt) const;
  // Every colliding pair of bodies once (slower: narrow phase on every candidate).
  [[nodiscard]] std::vector<CollidingPair> all_collisions(const Eigen::VectorXd& q,
                                                          std::optional<double> gripper_width = std::nullopt) const;
  // The smallest distance (m) over every pair in_collision checks, by fcl::distance; 0 or negative
  // (minus a penetration depth) when some pair touches; +infinity when nothing is checked.
  [[nodiscard]] double clearance(const Eigen::VectorXd& q, std::optional<double> gripper_width = std::nullopt) const;

  // A lower bound (m) of how far any body may move, relative to the scene or to another link,
  // before a checked pair touches: the smallest distance of the checked pairs, at most `cap`
  // (pairs farther apart are not measured), less 0.1 mm for FCL's distance tolerance. 0 or less
  // when some pair touches or comes that close.
  [[nodiscard]] double clearance_within(const Eigen::VectorXd& q, double cap,
                                        std::optional<double> gripper_width = std::nullopt) const;
  // An upper bound (m) of how far any point of the arm or the attached object moves, relative to
  // the base and to every link, between the configurations a and b: the sum over the joints of
  // |b_j - a_j| times a bound of the distance from joint j's axis of every body it moves. So any
  // state b with motion_bound(a, b) < clearance_within(a, ...) is collision-free, whatever the
  // path to it.
  [[nodiscard]] double motion_bound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  // True when every state of the straight joint-space motion from a to b is within the limits
  // and collision-free: proven by covering the segment with such balls around checked states
  // (bisecting where two neighbours' balls do not meet), not by sampling, so no contact hides
  // between checked states. A contact within 0.1 mm (the distance tolerance) is refused.
  [[nodiscard]] bool motion_free(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                 std::optional<double> gripper_width = std::nullopt) const;
  // motion_free for every segment of a waypoint path (a single state: that it is free; none: true).
  // A densely sampled path (a trajectory's 1 ms samples) costs a check every few samples only.
  [[nodiscard]] bool path_free(const std::vector<Eigen::VectorXd>& path,
                               std::optional<double> gripper_width = std::nullopt) const;
  // path_free as a function, for plan_joint_motion and time_path; it refers to this world, which
  // must outlive it.
  [[nodiscard]] std::function<bool(const std::vector<Eigen::VectorXd>&)> path_validity_function(
      std::optional<double> gripper_width = std::nullopt) const;

  // within_limits(q) && !in_collision(q, gripper_width), for an OMPL StateValidityChecker. The
  // function refers to this world, which must outlive it; a q of the wrong size is invalid.
  [[nodiscard]] std::function<bool(const Eigen::VectorXd&)> validity_function(
      std::optional<double> gripper_width = std::nullopt) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace showme::planner
