#include "showme/planner/planning_context.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <utility>

#include "request_support.hpp"
#include "showme/core/error.hpp"
#include "showme/planner/collision_world.hpp"
#include "showme/planner/inverse_kinematics.hpp"
#include "showme/planner/motion_planner.hpp"
#include "showme/planner/primitive_planner.hpp"
#include "showme/planner/trajectory_timing.hpp"

namespace showme::planner {
namespace {

using detail::refused;
using detail::to_vector;
using detail::unit_pose;

// The first thing wrong with a joint or pose goal, or "".
std::string goal_problem(const RobotModel& model, const PlanRequest& request) {
  const auto dof = model.dof();
  if (request.goal_kind == GoalKind::kJoints) {
    if (request.goal_positions.size() != dof) {
      return fmt::format("goal_positions has {} values, the arm has {} joints", request.goal_positions.size(), dof);
    }
    if (!std::all_of(request.goal_positions.begin(), request.goal_positions.end(),
                     [](double v) { return std::isfinite(v); })) {
      return "goal_positions holds a value that is not finite";
    }
  } else {
    if (!unit_pose(request.goal_pose)) return "goal_pose is not finite or its quaternion not of unit length";
    if (std::abs(request.goal_pose.orientation.norm() - 1.0) > 1e-3)
      return "goal_pose's orientation is not a unit quaternion";
  }
  return "";
}

}  // namespace

PlanningContext::PlanningContext(RobotModel model) : model_(std::move(model)), self_collision_(model_) {}

PlanningContext::PlanningContext(RobotModel model, SelfCollisionModel self_collision)
    : model_(std::move(model)), self_collision_(std::move(self_collision)) {
  if (!self_collision_.fits(model_)) {
    throw InvalidInputError("planning context: the self-collision model was sampled for another robot model");
  }
}

CollisionWorld PlanningContext::collision_world(CollisionWorldOptions options) const {
  return CollisionWorld(model_, self_collision_, std::move(options));
}

PlanReply plan_request(const PlanningContext& context, const PlanRequest& request) {
  const RobotModel& model = context.model();
  if (request.goal_kind == GoalKind::kPrimitive) return plan_primitive(context, request);
  std::string problem = detail::common_problem(model, request);
  if (problem.empty()) problem = goal_problem(model, request);
  if (!problem.empty()) return refused(PlanStatus::kInvalidRequest, problem);
  try {
    CollisionWorld world = context.collision_world();
    detail::populate_world(world, request.scene, request.attached_object, request.allowed_contacts);
    const double width = request.start_gripper_width;
    const StateValidity valid = world.validity_function(width);
    const PathValidity certified = world.path_validity_function(width);
    const Eigen::VectorXd start = to_vector(request.start_positions);
    if (auto refusal = detail::start_refusal(world, start, width)) return *refusal;

    const auto started = std::chrono::steady_clock::now();
    Eigen::VectorXd goal;
    if (request.goal_kind == GoalKind::kJoints) {
      goal = to_vector(request.goal_positions);
      if (!model.within_limits(goal, 1e-9))
        return refused(PlanStatus::kGoalInCollision, "the goal state is outside the joint limits");
      if (const auto pair = world.first_collision(goal, width)) {
        return refused(PlanStatus::kGoalInCollision,
                       fmt::format("the goal state collides: {} with {}", pair->first, pair->second));
      }
    } else {
      const InverseKinematics ik(model);
      const auto goals = detail::goal_states(ik, world, request.goal_pose.to_isometry(), start, width);
      if (goals.status != PlanStatus::kSuccess) {
        return refused(goals.status, goals.status == PlanStatus::kNoIkSolution
                                         ? "no joint state within the limits reaches the goal pose"
                                         : "every inverse kinematics solution of the goal pose collides");
      }
      goal = goals.states.front();
    }

    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const auto motion =
        detail::joint_motion(model, valid, start, goal, request.planner, request.time_limit_s - spent, certified);
    if (motion.status != PlanStatus::kSuccess) {
      return refused(motion.status == PlanStatus::kTimeout ? PlanStatus::kTimeout : PlanStatus::kPlanningFailed,
                     motion.message);
    }

    const auto timing = std::chrono::steady_clock::now();
    const TimedPath timed =
        time_path(model, motion.path, valid, request.velocity_scaling, request.acceleration_scaling, 0.005, certified);
    if (!timed.collision_free) {
      return refused(PlanStatus::kPlanningFailed, "the timed path could not be proven collision-free");
    }
    PlanReply reply;
    reply.trajectory = timed.trajectory;
    reply.gripper_width = width;
    reply.parameterization_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - timing).count();
    reply.planning_time_s = motion.planning_time_s + spent;
    reply.simplification_time_s = motion.simplification_time_s;
    reply.status = PlanStatus::kSuccess;
    reply.message = fmt::format("{} waypoints, {:.3f} s of motion{}", motion.path.size(), timed.duration_s,
                                timed.blended ? "" : " (corners not blended: a blend would collide)");
    return reply;
  } catch (const InvalidInputError& error) {
    return refused(PlanStatus::kInvalidRequest, error.what());
  } catch (const std::exception& error) {
    return refused(PlanStatus::kPlanningFailed, fmt::format("planning failed: {}", error.what()));
  }
}

}  // namespace showme::planner
