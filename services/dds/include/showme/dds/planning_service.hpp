// The planner's request/reply service: what a Requester or Replier of it sends and receives.
#pragma once

#include <dds/dds.h>

#include <string_view>

#include "showme/core/planning.hpp"
#include "showme_planning.h"

namespace showme::dds {

struct PlanningService {
  using Request = PlanRequest;
  using Reply = PlanReply;
  using RequestMessage = showme_v2_PlanRequestMessage;
  using ReplyMessage = showme_v2_PlanReplyMessage;
  static constexpr std::string_view kDefaultName = "planner";
  static const dds_topic_descriptor_t* request_descriptor() { return &showme_v2_PlanRequestMessage_desc; }
  static const dds_topic_descriptor_t* reply_descriptor() { return &showme_v2_PlanReplyMessage_desc; }
};

}  // namespace showme::dds
