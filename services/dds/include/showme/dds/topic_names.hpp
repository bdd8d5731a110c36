// showme's topics. Each descriptor binds a topic's name, its type and the QoS profile its
// readers and writers use, as docs/topics.md lists them, so that a reader cannot pair a name
// with the wrong type. Types evolve by a version in the name (v1), never in place.
#pragma once

#include <string>
#include <string_view>

#include "showme/core/element_poses.hpp"
#include "showme/core/execution.hpp"
#include "showme/core/scene_graph.hpp"
#include "showme/core/segmentation.hpp"
#include "showme/core/task_plan.hpp"
#include "showme/core/trajectory.hpp"
#include "showme/dds/qos.hpp"

namespace showme::dds {

// A topic whose samples are T's. The name is a view: a literal, or a string that outlives the
// descriptor (readers and writers keep a copy of it).
template <class T>
struct Topic {
  using Type = T;
  std::string_view name;
  QosProfile profile;
};

namespace topics {

// From a file replayed (every sample arrives), and from a live source (a camera, the simulated
// world: the latest sample wins). One topic: docs/topics.md gives it both profiles.
inline constexpr Topic<FramePoses> kElementPoses{"showme/v2/element_poses", QosProfile::kStream};
inline constexpr Topic<FramePoses> kLiveElementPoses{"showme/v2/element_poses", QosProfile::kLive};
inline constexpr Topic<SceneGraph> kSceneGraphs{"showme/v2/scene_graphs", QosProfile::kStream};
inline constexpr Topic<Segmentation> kSegmentations{"showme/v2/segmentations", QosProfile::kLatched};
inline constexpr Topic<TaskPlan> kTaskPlans{"showme/v2/task_plans", QosProfile::kLatched};
inline constexpr Topic<TrajectoryCommand> kTrajectoryCommands{"showme/v2/trajectory_commands", QosProfile::kCommand};
inline constexpr Topic<TrajectoryResult> kTrajectoryResults{"showme/v2/trajectory_results", QosProfile::kCommand};
inline constexpr Topic<JointState> kJointStates{"showme/v2/joint_states", QosProfile::kLive};
inline constexpr Topic<GripperCommand> kGripperCommands{"showme/v2/gripper_commands", QosProfile::kCommand};
inline constexpr Topic<NodeStatus> kNodeStatuses{"showme/v2/node_statuses", QosProfile::kLatched};

// Every topic above once, for a tool that picks one by name at run time (showme echo): calls
// `visitor(topic)` with each descriptor, in docs/topics.md's order. Element poses come with kLive,
// whose best-effort reader matches the stream's reliable writers as well as the live ones.
template <class Visitor>
void for_each_topic(Visitor&& visitor) {
  visitor(kLiveElementPoses);
  visitor(kSceneGraphs);
  visitor(kSegmentations);
  visitor(kTaskPlans);
  visitor(kTrajectoryCommands);
  visitor(kTrajectoryResults);
  visitor(kJointStates);
  visitor(kGripperCommands);
  visitor(kNodeStatuses);
}

}  // namespace topics

namespace detail {
// showme/v2/<service>/<direction>.
[[nodiscard]] std::string service_topic_name(std::string_view service, std::string_view direction);
}  // namespace detail

// The request and reply topics of a request/reply Service under a name chosen at run time
// (showme/v2/<service>/request and .../reply), with the request/reply profile. Owns their names.
template <class Service>
class ServiceTopics {
 public:
  explicit ServiceTopics(std::string_view service_name)
      : request_name_(detail::service_topic_name(service_name, "request")),
        reply_name_(detail::service_topic_name(service_name, "reply")) {}

  [[nodiscard]] Topic<typename Service::RequestMessage> request() const noexcept {
    return {request_name_, QosProfile::kRequestReply};
  }
  [[nodiscard]] Topic<typename Service::ReplyMessage> reply() const noexcept {
    return {reply_name_, QosProfile::kRequestReply};
  }

 private:
  std::string request_name_;
  std::string reply_name_;
};

}  // namespace showme::dds
