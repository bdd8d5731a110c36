#include "request_support.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace showme::planner::detail {
namespace {

// How much clearance (m) is worth one radian of joint motion when ranking IK solutions.
constexpr double kClearancePerRadian = 0.05;

// Far beyond any workcell and any primitive, and small enough that one request cannot occupy the
// planner for everyone else or fill its memory: refused as absurd rather than attempted.
constexpr double kMaxTimeLimitS = 300.0;
constexpr std::size_t kMaxSceneObjects = 10'000;
constexpr std::size_t kMaxAllowedContacts = 10'000;

}  // namespace

PlanReply refused(PlanStatus status, std::string message) {
  PlanReply reply;
  reply.status = status;
  reply.message = std::move(message);
  return reply;
}

bool finite(const Pose& pose) { return pose.position.allFinite() && pose.orientation.coeffs().allFinite(); }

bool unit_pose(const Pose& pose) { return finite(pose) && std::abs(pose.orientation.norm() - 1.0) <= 1e-3; }

Eigen::VectorXd to_vector(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

std::string common_problem(const RobotModel& model, const PlanRequest& request) {
  const auto dof = model.dof();
  if (request.start_positions.size() != dof) {
    return fmt::format("start_positions has {} values, the arm has {} joints", request.start_positions.size(), dof);
  }
  if (!std::all_of(request.start_positions.begin(), request.start_positions.end(),
                   [](double v) { return std::isfinite(v); })) {
    return "start_positions holds a value that is not finite";
  }
  if (!std::isfinite(request.start_gripper_width) || request.start_gripper_width < 0.0 ||
      request.start_gripper_width > model.hand().max_opening() + 1e-9) {
    return fmt::format("start_gripper_width {} is outside 0 ... {} m", request.start_gripper_width,
                       model.hand().max_opening());
  }
  const auto names = planner_names();
  if (std::find(names.begin(), names.end(), request.planner) == names.end()) {
    return fmt::format("no OMPL planner named '{}' (have: {})", request.planner, fmt::join(names, ", "));
  }
  if (!(request.time_limit_s > 0.0) || !std::isfinite(request.time_limit_s)) return "time_limit_s must be positive";
  if (request.time_limit_s > kMaxTimeLimitS) {
    return fmt::format("time_limit_s {} is over the planner's {} s", request.time_limit_s, kMaxTimeLimitS);
  }
  if (request.scene.size() > kMaxSceneObjects) {
    return fmt::format("the scene has {} objects, more than the planner's {}", request.scene.size(), kMaxSceneObjects);
  }
  if (request.allowed_contacts.size() > kMaxAllowedContacts) {
    return fmt::format("{} allowed contacts, more than the planner's {}", request.allowed_contacts.size(),
                       kMaxAllowedContacts);
  }
  for (const double scaling : {request.velocity_scaling, request.acceleration_scaling}) {
    if (!(scaling > 0.0 && scaling <= 1.0)) return fmt::format("scaling {} is outside (0, 1]", scaling);
  }
  for (const auto& object : request.scene) {
    if (!unit_pose(object.pose)) {
      return fmt::format("scene object '{}' has a pose that is not finite or whose quaternion is not of unit length",
                         object.name);
    }
  }
  if (request.attached_object && !unit_pose(request.attached_object->pose)) {
    return "the attached object's pose is not finite or its quaternion not of unit length";
  }
  return "";
}

void populate_world(CollisionWorld& world, const std::vector<SceneObject>& scene,
                    const std::optional<SceneObject>& attached, const std::vector<std::string>& attached_contacts) {
  world.set_objects(scene);
  for (const auto& object : scene) world.allow(world.model().links().front().name, object.name);
  if (attached) {
    world.attach(*attached);
    for (const auto& contact : attached_contacts) {
      if (world.has_object(contact)) world.allow_attached_contact(contact);
    }
  }
}

std::string collision_text(const CollisionWorld& world, const Eigen::VectorXd& q, double gripper_width) {
  if (!world.model().within_limits(q, 1e-9)) return "outside the joint limits";
  if (const auto pair = world.first_collision(q, gripper_width))
    return fmt::format("{} with {}", pair->first, pair->second);
  return "no collision";
}

std::optional<PlanReply> start_refusal(const CollisionWorld& world, const Eigen::VectorXd& start,
                                       double gripper_width) {
  if (!world.model().within_limits(start, 1e-9)) {
    return refused(PlanStatus::kStartInCollision, "the start state is outside the joint limits");
  }
  if (const auto pair = world.first_collision(start, gripper_width)) {
    return refused(PlanStatus::kStartInCollision,
                   fmt::format("the start state collides: {} with {}", pair->first, pair->second));
  }
  return std::nullopt;
}

GoalStates goal_states(const InverseKinematics& ik, const CollisionWorld& world, const Eigen::Isometry3d& target,
                       const Eigen::VectorXd& seed, double gripper_width, std::size_t max_solutions) {
  // Solutions in collision are refused; the others ranked by joint motion, less some credit for
  // clearance so that a solution brushing an obstacle loses to one nearly as near.
  const IkCost cost = [&](const Eigen::VectorXd& q, double distance) -> std::optional<double> {
    if (world.in_collision(q, gripper_width)) return std::nullopt;
    return distance - std::min(world.clearance(q, gripper_width), 0.2) / kClearancePerRadian;
  };
  GoalStates goals;
  for (auto& solution : ik.solve_many(target, seed, max_solutions, cost)) goals.states.push_back(std::move(solution.q));
  if (goals.states.empty()) {
    const auto nearest = ik.solve(target, seed);
    goals.status = nearest ? PlanStatus::kGoalInCollision : PlanStatus::kNoIkSolution;
    // The solution nearest the seed names what is in the way, so a user can see which object to move.
    goals.message = nearest ? fmt::format("every inverse kinematics solution collides (the nearest: {})",
                                          collision_text(world, *nearest, gripper_width))
                            : "no joint state within the limits reaches it";
  }
  return goals;
}

JointMotion joint_motion(const RobotModel& model, const StateValidity& valid, const Eigen::VectorXd& start,
                         const Eigen::VectorXd& goal, const std::string& planner, double time_limit_s,
                         const PathValidity& certified) {
  MotionPlanningOptions options;
  options.planner = planner;
  options.time_limit_s = std::max(0.01, time_limit_s);
  MotionPlan plan = plan_joint_motion(model.limits(), valid, start, goal, options, certified);
  JointMotion motion;
  motion.planning_time_s = plan.planning_time_s;
  motion.simplification_time_s = plan.simplification_time_s;
  switch (plan.status) {
    case MotionPlanStatus::kSolved:
      motion.path = std::move(plan.path);
      return motion;
    case MotionPlanStatus::kTimeout:
      motion.status = PlanStatus::kTimeout;
      break;
    case MotionPlanStatus::kStartInvalid:
      motion.status = PlanStatus::kStartInCollision;
      break;
    case MotionPlanStatus::kGoalInvalid:
      motion.status = PlanStatus::kGoalInCollision;
      break;
    case MotionPlanStatus::kUnknownPlanner:
    case MotionPlanStatus::kInvalidInput:
      motion.status = PlanStatus::kInvalidRequest;
      break;
  }
  motion.message = plan.message;
  return motion;
}

}  // namespace showme::planner::detail
