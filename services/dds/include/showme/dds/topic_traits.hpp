// What the typed readers and writers need to know of each topic type: its generated C struct and
// topic descriptor. One specialization per top-level IDL type.
#pragma once

#include <dds/dds.h>

#include "showme/dds/conversions.hpp"
#include "showme_control.h"
#include "showme_execution.h"

namespace showme::dds {

template <class Domain>
struct TopicTraits;  // undefined: only the types below travel as topics

#define SHOWME_DDS_TOPIC_TYPE(Domain, CName)                                    \
  template <>                                                                   \
  struct TopicTraits<Domain> {                                                  \
    using CType = CName;                                                        \
    static const dds_topic_descriptor_t* descriptor() { return &CName##_desc; } \
  }

SHOWME_DDS_TOPIC_TYPE(FramePoses, showme_v2_ElementPoses);
SHOWME_DDS_TOPIC_TYPE(SceneGraph, showme_v2_SceneGraph);
SHOWME_DDS_TOPIC_TYPE(Segmentation, showme_v2_Segmentation);
SHOWME_DDS_TOPIC_TYPE(TaskPlan, showme_v2_TaskPlan);
SHOWME_DDS_TOPIC_TYPE(TrajectoryCommand, showme_v2_TrajectoryCommand);
SHOWME_DDS_TOPIC_TYPE(TrajectoryResult, showme_v2_TrajectoryResult);
SHOWME_DDS_TOPIC_TYPE(JointState, showme_v2_JointState);
SHOWME_DDS_TOPIC_TYPE(GripperCommand, showme_v2_GripperCommand);
SHOWME_DDS_TOPIC_TYPE(NodeStatus, showme_v2_NodeStatus);
// Keyless: they travel inside the planner service's messages, and alone for tools and tests.
SHOWME_DDS_TOPIC_TYPE(PlanRequest, showme_v2_PlanRequest);
SHOWME_DDS_TOPIC_TYPE(PlanReply, showme_v2_PlanReply);
// The probe of `showme bench dds`.
SHOWME_DDS_TOPIC_TYPE(Ping, showme_v2_Ping);

#undef SHOWME_DDS_TOPIC_TYPE

}  // namespace showme::dds
