// What the DDS tests and their peer process agree on: topic names, and the deterministic answer
// the test replier gives, so that each client can tell its own reply from anyone else's.
#pragma once

#include <fmt/format.h>

#include <string>
#include <string_view>
#include <typeinfo>

#include "showme/core/planning.hpp"
#include "showme/core/segmentation.hpp"
#include "showme/dds/topic_names.hpp"

namespace showme::testing {

inline constexpr dds::Topic<TaskPlan> kLatchedPlans{"showme/v2/test/latched_task_plans", dds::QosProfile::kLatched};

// typeid names differ between compilers, but both processes come from the same build; only
// [A-Za-z0-9_] survive into the topic name.
template <class T>
std::string echo_topic() {
  std::string name;
  for (const char c : std::string_view(typeid(T).name())) {
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_') name += c;
  }
  return "showme/v2/test/echo/" + name;
}

// The echo peer's topics of type T: it reads <echo_topic>/in and writes <echo_topic>/out.
template <class T>
class EchoTopics {
 public:
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] dds::Topic<T> in() const noexcept { return {in_, dds::QosProfile::kCommand}; }
  [[nodiscard]] dds::Topic<T> out() const noexcept { return {out_, dds::QosProfile::kCommand}; }

 private:
  std::string name_ = echo_topic<T>();
  std::string in_ = name_ + "/in";
  std::string out_ = name_ + "/out";
};

inline PlanRequest request_of(int client, int call) {
  PlanRequest request;
  request.planner = fmt::format("client{}", client);
  request.start_positions = {static_cast<double>(client), static_cast<double>(call), 0.5, -1.0, 0.0, 1.5, 0.8};
  request.time_limit_s = 0.001 * call;
  return request;
}

inline PlanReply answer_of(const PlanRequest& request) {
  PlanReply reply;
  reply.status = PlanStatus::kSuccess;
  reply.message = fmt::format("{} asked for {} joints", request.planner, request.start_positions.size());
  JointTrajectoryPoint point;
  point.positions = request.start_positions;
  point.time_from_start = request.time_limit_s;
  reply.trajectory.points.push_back(point);
  return reply;
}

}  // namespace showme::testing
