// One conversion per IDL type between showme's C++ domain types and the idlc-generated C structs.
// to_c fills a zeroed C struct with memory that dds_sample_free(..., DDS_FREE_CONTENTS) releases;
// from_c throws InvalidInputError for what no sane writer sends (an enum value out of range).
#pragma once

#include "showme/core/element_poses.hpp"
#include "showme/core/error.hpp"
#include "showme/core/execution.hpp"
#include "showme/core/planning.hpp"
#include "showme/core/pose.hpp"
#include "showme/core/scene_graph.hpp"
#include "showme/core/segmentation.hpp"
#include "showme/core/task_plan.hpp"
#include "showme/core/trajectory.hpp"

#include "showme/dds/ping.hpp"
#include "showme_bench.h"
#include "showme_execution.h"
#include "showme_perception.h"
#include "showme_planning.h"
#include "showme_scene_graph.h"
#include "showme_segmentation.h"
#include "showme_task_plan.h"

namespace showme::dds {

#define SHOWME_DDS_CONVERSION(Domain, CType)  \
  void to_c(const Domain& value, CType& out); \
  void from_c(const CType& value, Domain& out)

SHOWME_DDS_CONVERSION(Pose, showme_v2_Pose);
SHOWME_DDS_CONVERSION(ElementPose, showme_v2_ElementPose);
SHOWME_DDS_CONVERSION(FramePoses, showme_v2_ElementPoses);
SHOWME_DDS_CONVERSION(SceneNode, showme_v2_SceneNode);
SHOWME_DDS_CONVERSION(HoEdge, showme_v2_HoEdge);
SHOWME_DDS_CONVERSION(OoEdge, showme_v2_OoEdge);
SHOWME_DDS_CONVERSION(SceneGraph, showme_v2_SceneGraph);
SHOWME_DDS_CONVERSION(InteractionUnit, showme_v2_InteractionUnit);
SHOWME_DDS_CONVERSION(Primitive, showme_v2_Primitive);
SHOWME_DDS_CONVERSION(Activity, showme_v2_Activity);
SHOWME_DDS_CONVERSION(Segmentation, showme_v2_Segmentation);
SHOWME_DDS_CONVERSION(ActivityPlan, showme_v2_ActivityPlan);
SHOWME_DDS_CONVERSION(TaskPlan, showme_v2_TaskPlan);
SHOWME_DDS_CONVERSION(JointTrajectoryPoint, showme_v2_JointTrajectoryPoint);
SHOWME_DDS_CONVERSION(JointTrajectory, showme_v2_JointTrajectory);
SHOWME_DDS_CONVERSION(TrajectoryCommand, showme_v2_TrajectoryCommand);
SHOWME_DDS_CONVERSION(TrajectoryResult, showme_v2_TrajectoryResult);
SHOWME_DDS_CONVERSION(JointState, showme_v2_JointState);
SHOWME_DDS_CONVERSION(GripperCommand, showme_v2_GripperCommand);
SHOWME_DDS_CONVERSION(SceneObject, showme_v2_SceneObject);
SHOWME_DDS_CONVERSION(PlanRequest, showme_v2_PlanRequest);
SHOWME_DDS_CONVERSION(PlanReply, showme_v2_PlanReply);
SHOWME_DDS_CONVERSION(NodeStatus, showme_v2_NodeStatus);
SHOWME_DDS_CONVERSION(Ping, showme_v2_Ping);

#undef SHOWME_DDS_CONVERSION

}  // namespace showme::dds
