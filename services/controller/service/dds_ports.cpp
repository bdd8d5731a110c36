#include "dds_ports.hpp"

#include "showme/dds/sample_source.hpp"
#include "showme/dds/topic_names.hpp"

namespace showme::controller {
DdsCommandSource::DdsCommandSource(const dds::Participant& participant)
    : trajectory_commands_(participant, dds::topics::kTrajectoryCommands),
      gripper_commands_(participant, dds::topics::kGripperCommands) {}

std::vector<Sourced<TrajectoryCommand>> DdsCommandSource::take_trajectory_commands() {
  return dds::take_sourced(trajectory_commands_);
}
std::vector<Sourced<GripperCommand>> DdsCommandSource::take_gripper_commands() {
  return dds::take_sourced(gripper_commands_);
}
SourceLiveliness DdsCommandSource::take_trajectory_liveliness() {
  return dds::take_source_liveliness(trajectory_commands_);
}
SourceLiveliness DdsCommandSource::take_gripper_liveliness() { return dds::take_source_liveliness(gripper_commands_); }

DdsControllerPublisher::DdsControllerPublisher(const dds::Participant& participant)
    : results_(participant, dds::topics::kTrajectoryResults),
      joint_states_(participant, dds::topics::kJointStates),
      element_poses_(participant, dds::topics::kLiveElementPoses) {}

}  // namespace showme::controller
