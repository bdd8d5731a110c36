// The primitives of docs/algorithm.md, "Primitives" (move_to a grasp or a placement, grasp,
// release, move_away, move_pattern) planned as one trajectory each: grasp and place poses from the
// scene's objects, joint-space motions between them, straight Cartesian approaches and retreats,
// all timed for the controller.
#pragma once

#include <Eigen/Core>

#include "showme/core/planning.hpp"
#include "showme/planner/planning_context.hpp"

namespace showme::planner {

// Distance (m) of the pre-grasp, pre-place and retreat from the grasp or place pose.
inline constexpr double kApproachDistance = 0.10;
// How far (m) below an object's top the tip grasps it, at most half the object's height.
inline constexpr double kGraspDepth = 0.02;
// What a top grasp leaves between the open fingers (the hand's full opening) and the object, m.
inline constexpr double kFingerMargin = 0.01;
// How far (m) release opens the fingers beyond the released object's faces, on each side: enough
// to let go of it and to leave it behind on the retreat, and no wider, so that the fingers keep
// away from what lies beside it. Where that is not free, down to kLeastReleaseGap.
inline constexpr double kReleaseGap = 0.005;
inline constexpr double kLeastReleaseGap = 0.001;
// The opening fingers come no nearer than this (m) to any other body they were farther from (the
// physics world counts a contact from 1 mm), and no nearer to one they were already within it of.
inline constexpr double kReleaseClearance = 0.003;
// A motion planned with a contact allowed (a descent, lift, retreat or stroke beside or on an
// object) is timed at this fraction of the request's velocity and acceleration scalings: under
// joint impedance control the arm follows a slow motion within a fraction of the clearances the
// planner keeps there, and a fast one not (docs/planner.md, "Speed near contact").
inline constexpr double kNearContactSpeed = 0.25;

// The Panda's ready pose (0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4), where move_away ends when it
// carries no release pose.
[[nodiscard]] Eigen::VectorXd ready_positions();

// Plans request.goal_primitive (docs/planner.md, "Primitives", says what each one plans). The
// request's scene holds the objects by name, attached_object the held one in the tip frame.
// Never throws: kInvalidRequest for an unknown object name, a NaN or non-unit quaternion in
// relative_pose or pattern, a placement without a held object; kNoIkSolution, kStartInCollision,
// kGoalInCollision, kTimeout, kPlanningFailed with a message naming the object and the segment.
// The reply's gripper_width is what the gripper moves to before the trajectory runs.
[[nodiscard]] PlanReply plan_primitive(const PlanningContext& context, const PlanRequest& request);

}  // namespace showme::planner
