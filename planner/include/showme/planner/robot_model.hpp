// The arm as the planner sees it, read from a URDF with urdfdom: the serial chain from the base
// link to the tool, its joint limits, and each link's collision shapes. Nothing Panda-specific is
// compiled in: another arm's URDF loads the same way.
#pragma once

#include <Eigen/Geometry>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "showme/planner/triangle_mesh.hpp"

namespace showme::planner {

struct JointLimits {
  double lower{0.0};  // rad (or m for a prismatic joint)
  double upper{0.0};
  double velocity{0.0};      // rad/s, from the URDF <limit velocity=...>
  double acceleration{0.0};  // rad/s^2, from the limits file (URDF has none)
  double jerk{0.0};          // rad/s^3, from the limits file when it gives one (0: not given)
};

// A collision shape in its link's frame. A capsule is the URDF's <cylinder> whose <collision name>
// ends in "_capsule": a cylinder of that radius and length with hemispheres on both ends (URDF has
// no capsule element). A <mesh> (OBJ) is checked as its convex hull, which contains it: give a
// concave link as several convex meshes.
struct CollisionShape {
  enum class Kind { kBox, kCylinder, kSphere, kCapsule, kConvex };
  Kind kind{Kind::kBox};
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};  // box: dx dy dz; cylinder/capsule: radius, length; sphere: radius
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  // link frame -> shape frame
  std::shared_ptr<const TriangleMesh> hull;  // kConvex: the hull in the shape frame, the mesh's scale applied
  std::filesystem::path mesh;                // kConvex: the mesh file it is the hull of
};

struct Link {
  std::string name;
  std::vector<CollisionShape> shapes;
};

// The gripper as the URDF gives it: the prismatic joints hanging off the chain (the fingers), each
// placed at half the gripper width. A model without such joints has a hand that does not open.
class Hand {
 public:
  Hand() = default;
  Hand(std::vector<std::string> finger_joints, double max_opening, double max_speed, double max_force = 0.0)
      : finger_joints_(std::move(finger_joints)),
        max_opening_(max_opening),
        max_speed_(max_speed),
        max_force_(max_force) {}

  // The widest opening (m): twice the smallest upper limit of the finger joints.
  [[nodiscard]] double max_opening() const { return max_opening_; }
  // The fastest opening speed (m/s): twice the smallest velocity limit of the finger joints.
  [[nodiscard]] double max_speed() const { return max_speed_; }
  // The grasping force (N) each finger can hold continuously: the smallest effort limit of the
  // finger joints (0 when the URDF gives none).
  [[nodiscard]] double max_force() const { return max_force_; }
  [[nodiscard]] const std::vector<std::string>& finger_joints() const { return finger_joints_; }

 private:
  std::vector<std::string> finger_joints_;
  double max_opening_{0.0};
  double max_speed_{0.0};
  double max_force_{0.0};
};

class RobotModel {
 public:
  // Throws InvalidInputError naming the file for a URDF urdfdom cannot parse, a base or tip link
  // it does not have, a chain with a joint of another type than revolute, prismatic or fixed
  // (continuous is taken as revolute without limits), a collision mesh it cannot find or read, or
  // a limits file that does not give every moving joint its acceleration.
  // The limits file: `joint_limits: {<joint>: {max_acceleration: <rad/s^2>, max_jerk: <rad/s^3>}}`,
  // max_jerk optional.
  RobotModel(const std::filesystem::path& urdf, const std::string& base_link, const std::string& tip_link,
             const std::filesystem::path& acceleration_limits_yaml);
  // The project's Panda (planner/urdf/panda.urdf, base panda_link0, tip panda_hand_tcp), found
  // beside the installed or built binaries or under SHOWME_DATA_DIR.
  [[nodiscard]] static RobotModel panda();

  [[nodiscard]] std::size_t dof() const;
  [[nodiscard]] const std::vector<std::string>& joint_names() const;
  [[nodiscard]] const std::vector<JointLimits>& limits() const;
  // Every link of the chain and the links hanging off it (the hand's fingers), base first.
  [[nodiscard]] const std::vector<Link>& links() const;
  // The fingers' limits, from their joints' <limit> elements.
  [[nodiscard]] const Hand& hand() const;

  // T_base_link of every link of links(), in that order, at joint positions q (size dof()); the
  // fingers' prismatic joints (not part of q) at half the gripper width each; unset: fully open
  // (hand().max_opening()).
  [[nodiscard]] std::vector<Eigen::Isometry3d> link_poses(const Eigen::VectorXd& q,
                                                          std::optional<double> gripper_width = std::nullopt) const;
  // The same into `poses` (resized to links().size()), so a caller's inner loop does not allocate.
  void link_poses(const Eigen::VectorXd& q, double gripper_width, std::vector<Eigen::Isometry3d>& poses) const;
  // reach[j][l]: an upper bound, over every configuration and finger opening, of the distance
  // between moving joint j's axis and the origin of link l when joint j moves link l; a negative
  // value when it does not. With it a caller bounds how far any point of a link can move for a
  // joint-space step (|dq_j| times the point's distance from axis j, summed over the joints).
  [[nodiscard]] const std::vector<std::vector<double>>& joint_reach() const;
  // The farthest the tip gets from the base frame's origin over the joint limits (m): no grasp
  // beyond it can be reached, and one within it may still not be. Found by gradient ascent from
  // fixed starts (within a few millimetres below the true farthest), the same on every call; it
  // costs some thousands of forward kinematics.
  [[nodiscard]] double tip_reach() const;
  // T_base_tip.
  [[nodiscard]] Eigen::Isometry3d tip_pose(const Eigen::VectorXd& q) const;
  // 6 x dof geometric Jacobian of the tip in the base frame, linear rows first.
  [[nodiscard]] Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const;
  // Both at once, for the inverse kinematics' inner loop (jacobian is resized to 6 x dof if needed).
  void tip_pose_and_jacobian(const Eigen::VectorXd& q, Eigen::Isometry3d& tip,
                             Eigen::Matrix<double, 6, Eigen::Dynamic>& jacobian) const;
  [[nodiscard]] bool within_limits(const Eigen::VectorXd& q, double tolerance = 0.0) const;

  [[nodiscard]] const std::string& base_link() const;
  [[nodiscard]] const std::string& tip_link() const;
  [[nodiscard]] const std::filesystem::path& urdf_path() const;
  // Index of the named link in links(), or nullopt.
  [[nodiscard]] std::optional<std::size_t> link_index(const std::string& name) const;

  ~RobotModel();
  RobotModel(RobotModel&&) noexcept;
  RobotModel& operator=(RobotModel&&) noexcept;
  RobotModel(const RobotModel&);
  RobotModel& operator=(const RobotModel&);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace showme::planner
