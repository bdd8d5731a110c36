// What a pipeline run left on its topics, seen by one DDS participant of the test's own: every node
// status the executive published, the demonstration's latched task plan, how many scene graphs the
// analysis published, and the latest frame of the simulated world's element poses. The same record
// comes from this process (loopback) or, as JSON, from the pipeline_checker helper run inside a
// network namespace, and is judged by one function (replica_expectations.hpp).
#pragma once

#include <dds/dds.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/element_poses.hpp"
#include "showme/core/execution.hpp"
#include "showme/core/scene_graph.hpp"
#include "showme/core/task_plan.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/reader.hpp"

namespace showme::testing {

struct PipelineObservation {
  std::vector<NodeStatus> statuses;  // every status received, in arrival order
  std::optional<TaskPlan> plan;      // the demonstration's latched plan
  std::size_t scene_graphs{0};       // graphs of the demonstration
  std::optional<FramePoses> world;   // the latest frame of the world stream
};

// The last status of each node id, in node id order.
[[nodiscard]] std::vector<NodeStatus> last_status_per_node(const PipelineObservation& observation);

// The record as JSON and back; the plan travels as its Behavior Tree XML, its activities read
// from it again as the executive reads a task.xml.
[[nodiscard]] nlohmann::json to_json(const PipelineObservation& observation);
[[nodiscard]] PipelineObservation observation_from_json(const nlohmann::json& json);

class PipelineObserver {
 public:
  // `demonstration`: the key of the plan, statuses and graphs; `world`: the key of the controller's
  // element poses.
  PipelineObserver(dds_domainid_t domain, std::string demonstration, std::string world);

  // Takes everything that arrived since the last call.
  void pump();

  // The root of the tree (node 0) reached success or failure: the executive is done.
  [[nodiscard]] bool executive_finished() const;

  // Pumps until `done()` holds or `timeout` passes; whether it holds.
  template <class Done>
  [[nodiscard]] bool pump_until(Done done, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      pump();
      if (done()) return true;
      if (std::chrono::steady_clock::now() >= deadline) return false;
      (void)statuses_.wait_for_data(std::chrono::milliseconds(20));
    }
  }

  // Pumps until a world frame numbered above the one seen now arrived `frames` times over: the
  // world as it is after whatever happened before the call (the executive's last release).
  [[nodiscard]] bool settle_world(std::uint64_t frames, std::chrono::milliseconds timeout);

  [[nodiscard]] const PipelineObservation& observation() const noexcept { return observation_; }

 private:
  std::string demonstration_;
  std::string world_;
  dds::Participant participant_;
  dds::Reader<NodeStatus> statuses_;
  dds::Reader<TaskPlan> plans_;
  dds::Reader<SceneGraph> graphs_;
  dds::Reader<FramePoses> poses_;
  PipelineObservation observation_;
};

}  // namespace showme::testing
