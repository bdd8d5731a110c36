// The controller service's ports over DDS: trajectory and gripper commands with their writers'
// publication handles as sources (the kCommand profile's lease tells when one is lost), results on
// showme/v2/trajectory_results, joint states, and the objects' poses on perception's topic.
#pragma once

#include <chrono>
#include <vector>

#include "showme/controller/controller_service.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/writer.hpp"

namespace showme::controller {

class DdsCommandSource final : public CommandSource {
 public:
  explicit DdsCommandSource(const dds::Participant& participant);
  [[nodiscard]] std::vector<Sourced<TrajectoryCommand>> take_trajectory_commands() override;
  [[nodiscard]] std::vector<Sourced<GripperCommand>> take_gripper_commands() override;
  [[nodiscard]] SourceLiveliness take_trajectory_liveliness() override;
  [[nodiscard]] SourceLiveliness take_gripper_liveliness() override;

 private:
  dds::Reader<TrajectoryCommand> trajectory_commands_;
  dds::Reader<GripperCommand> gripper_commands_;
};

class DdsControllerPublisher final : public ControllerPublisher {
 public:
  explicit DdsControllerPublisher(const dds::Participant& participant);
  void publish(const TrajectoryResult& result) override { results_.write(result); }
  void publish(const JointState& state) override { joint_states_.write(state); }
  void publish(const FramePoses& poses) override { element_poses_.write(poses); }
  // False unless every reader acknowledged the results written.
  [[nodiscard]] bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    return results_.wait_for_acknowledgments(timeout);
  }

 private:
  dds::Writer<TrajectoryResult> results_;
  dds::Writer<JointState> joint_states_;
  dds::Writer<FramePoses> element_poses_;
};

}  // namespace showme::controller
