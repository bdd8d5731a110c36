// The perception service's port over DDS: its writer of showme/v2/element_poses (kStream for a
// file, every frame delivered; kLive for a camera, the latest frame wins).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>

#include "showme/dds/participant.hpp"
#include "showme/dds/qos.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/writer.hpp"
#include "showme/perception/pose_publication.hpp"

namespace showme::perception {

class DdsPosesSink final : public FramePosesSink {
 public:
  DdsPosesSink(const dds::Participant& participant, const dds::Topic<FramePoses>& topic);
  void publish(const FramePoses& poses) override { writer_.write(poses); }

  // Waits until `count` subscribers matched (none for 0): true then, false when `stop_requested`
  // returned true first; throws TimeoutError when they did not within `timeout_s`.
  [[nodiscard]] bool wait_for_subscribers(int count, double timeout_s,
                                          const std::function<bool()>& stop_requested) const;
  // False unless every subscriber acknowledged everything published.
  [[nodiscard]] bool wait_for_acknowledgments(std::chrono::milliseconds timeout) const {
    return writer_.wait_for_acknowledgments(timeout);
  }

 private:
  dds::Writer<FramePoses> writer_;
};

}  // namespace showme::perception
