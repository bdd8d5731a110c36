#include "pipeline_observer.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

#include "showme/bt/activity_tree.hpp"
#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/dds/topic_names.hpp"

namespace showme::testing {
namespace {

nlohmann::json pose_json(const ElementPose& element) {
  const auto& p = element.pose.position;
  const auto& q = element.pose.orientation;
  return {{"name", element.name}, {"position", {p.x(), p.y(), p.z()}}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
}

ElementPose pose_from_json(const nlohmann::json& json) {
  ElementPose element;
  element.name = json.at("name").get<std::string>();
  const auto& p = json.at("position");
  const auto& q = json.at("orientation");
  element.pose.position = {p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()};
  element.pose.orientation =
      Eigen::Quaterniond(q.at(3).get<double>(), q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>());
  return element;
}

}  // namespace

std::vector<NodeStatus> last_status_per_node(const PipelineObservation& observation) {
  std::map<std::uint32_t, NodeStatus> last;
  for (const auto& status : observation.statuses) last[status.node_id] = status;
  std::vector<NodeStatus> nodes;
  for (auto& [id, status] : last) nodes.push_back(std::move(status));
  return nodes;
}

nlohmann::json to_json(const PipelineObservation& observation) {
  nlohmann::json json;
  json["statuses"] = nlohmann::json::array();
  for (const auto& status : observation.statuses) {
    json["statuses"].push_back({{"demonstration", status.demonstration},
                                {"node_id", status.node_id},
                                {"node_name", status.node_name},
                                {"node_type", status.node_type},
                                {"state", static_cast<int>(status.state)},
                                {"reason", status.reason},
                                {"time_s", status.time_s}});
  }
  if (observation.plan) {
    json["plan"] = {{"demonstration", observation.plan->demonstration},
                    {"behavior_tree_xml", observation.plan->behavior_tree_xml}};
  }
  json["scene_graphs"] = observation.scene_graphs;
  if (observation.world) {
    nlohmann::json elements = nlohmann::json::array();
    for (const auto& element : observation.world->elements) elements.push_back(pose_json(element));
    json["world"] = {{"demonstration", observation.world->demonstration},
                     {"frame", observation.world->frame},
                     {"time_s", observation.world->time_s},
                     {"elements", elements}};
  }
  return json;
}

PipelineObservation observation_from_json(const nlohmann::json& json) {
  PipelineObservation observation;
  for (const auto& item : json.at("statuses")) {
    NodeStatus status;
    status.demonstration = item.at("demonstration").get<std::string>();
    status.node_id = item.at("node_id").get<std::uint32_t>();
    status.node_name = item.at("node_name").get<std::string>();
    status.node_type = item.at("node_type").get<std::string>();
    status.state = static_cast<NodeState>(item.at("state").get<int>());
    status.reason = item.at("reason").get<std::string>();
    status.time_s = item.at("time_s").get<double>();
    observation.statuses.push_back(std::move(status));
  }
  if (json.contains("plan")) {
    TaskPlan plan;
    plan.demonstration = json["plan"].at("demonstration").get<std::string>();
    plan.behavior_tree_xml = json["plan"].at("behavior_tree_xml").get<std::string>();
    plan.activities = bt::activities_of(bt::load_behavior_tree(plan.behavior_tree_xml, "the observed task plan"));
    observation.plan = std::move(plan);
  }
  observation.scene_graphs = json.at("scene_graphs").get<std::size_t>();
  if (json.contains("world")) {
    FramePoses world;
    world.demonstration = json["world"].at("demonstration").get<std::string>();
    world.frame = json["world"].at("frame").get<std::uint64_t>();
    world.time_s = json["world"].at("time_s").get<double>();
    for (const auto& element : json["world"].at("elements")) world.elements.push_back(pose_from_json(element));
    observation.world = std::move(world);
  }
  return observation;
}

PipelineObserver::PipelineObserver(dds_domainid_t domain, std::string demonstration, std::string world)
    : demonstration_(std::move(demonstration)),
      world_(std::move(world)),
      participant_(domain),
      statuses_(participant_, dds::topics::kNodeStatuses),
      plans_(participant_, dds::topics::kTaskPlans),
      graphs_(participant_, dds::topics::kSceneGraphs),
      // Live, as the executive reads it: the controller offers no more.
      poses_(participant_, dds::topics::kLiveElementPoses) {}

void PipelineObserver::pump() {
  for (auto& status : statuses_.take_all()) {
    if (status.demonstration == demonstration_) observation_.statuses.push_back(std::move(status));
  }
  for (auto& plan : plans_.take_all()) {
    if (plan.demonstration == demonstration_) observation_.plan = std::move(plan);
  }
  for (const auto& graph : graphs_.take_all())
    observation_.scene_graphs += graph.demonstration == demonstration_ ? 1 : 0;
  // Perception's stream of the demonstration comes on the same topic under another key.
  for (auto& frame : poses_.take_all()) {
    if (frame.demonstration == world_ && !frame.end_of_stream) observation_.world = std::move(frame);
  }
}

bool PipelineObserver::executive_finished() const {
  return std::any_of(observation_.statuses.begin(), observation_.statuses.end(), [](const NodeStatus& status) {
    return status.node_id == 0 && (status.state == NodeState::kSuccess || status.state == NodeState::kFailure);
  });
}

bool PipelineObserver::settle_world(std::uint64_t frames, std::chrono::milliseconds timeout) {
  pump();
  const std::uint64_t now = observation_.world ? observation_.world->frame : 0;
  return pump_until([&] { return observation_.world && observation_.world->frame >= now + frames; }, timeout);
}

}  // namespace showme::testing
