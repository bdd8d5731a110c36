#include "showme/evaluation/replica_evaluation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/core/error.hpp"
#include "showme/dataset/task_catalog.hpp"
#include "showme/executive/simulated_cell.hpp"
#include "showme/executive/task_executor.hpp"

namespace showme::evaluation {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
// m: the Panda's base stands this far before the nearest object's centre, and the table reaches
// this far around the objects (more behind the base, where the arm's own links are).
constexpr double kBaseStandOff = 0.2;
constexpr double kTableMargin = 0.2;
constexpr double kTableThickness = 0.04;
constexpr double kOpenBoxWall = 0.01;  // the generator's open boxes have 1 cm walls and floor

const ObjectDescription* description_of(const SceneDescription& scene, const std::string& name) {
  const auto found = std::find_if(scene.objects.begin(), scene.objects.end(),
                                  [&](const ObjectDescription& object) { return object.name == name; });
  return found == scene.objects.end() ? nullptr : &*found;
}

}  // namespace

bool ReplicaCase::succeeded() const {
  if (!executed || !unplanned_contacts.empty() || !slips.empty()) return false;
  return std::all_of(placements.begin(), placements.end(), [](const executive::PlacementError& placement) {
    return placement.placed && placement.position_error_m <= kReplicaPositionTolerance &&
           placement.yaw_error_rad <= kReplicaYawToleranceDeg * kDegree;
  });
}

Workcell demonstration_workcell(const dataset::Demonstration& demonstration, const TaskPlan& plan) {
  Workcell cell;
  Eigen::Vector2d low = Eigen::Vector2d::Constant(1e9);
  Eigen::Vector2d high = -low;
  if (demonstration.poses.samples.empty()) {
    throw InvalidInputError(fmt::format("{}: an empty pose stream has no arrangement", demonstration.id));
  }
  const std::int64_t first_frame = demonstration.poses.samples.front().frame;
  for (const PoseSample& sample : demonstration.poses.samples) {
    if (sample.frame != first_frame || !demonstration.scene.is_object(sample.element)) continue;
    const ObjectDescription* description = description_of(demonstration.scene, sample.element);
    if (description == nullptr || !description->size) {
      throw InvalidInputError(fmt::format("{}: object '{}' has no size", demonstration.id, sample.element));
    }
    cell.objects.push_back({sample.element, ShapeType::kBox, *description->size, sample.pose});
    low = low.cwiseMin(sample.pose.position.head<2>());
    high = high.cwiseMax(sample.pose.position.head<2>());
  }
  if (cell.objects.empty()) {
    throw InvalidInputError(fmt::format("{}: no object at the first frame", demonstration.id));
  }
  // What is put inside something (below its top face and within its footprint) goes into an open
  // box; what is put beside something below its top (a glass against another) does not.
  std::set<std::string> containers;
  for (const ActivityPlan& activity : plan.activities) {
    for (const Primitive& primitive : activity.primitives) {
      if (primitive.type != PrimitiveType::kMoveTo || primitive.target.empty() || !primitive.relative_pose) continue;
      const SceneObject* target = cell.find_object(primitive.target);
      if (target == nullptr) continue;
      const Eigen::Vector3d& at = primitive.relative_pose->position;
      if (at.z() < 0.5 * target->dimensions[2] && std::abs(at.x()) < 0.5 * target->dimensions[0] &&
          std::abs(at.y()) < 0.5 * target->dimensions[1]) {
        containers.insert(primitive.target);
      }
    }
  }
  for (const std::string& name : containers) cell.open_boxes.push_back({name, kOpenBoxWall});

  const Eigen::Vector2d middle = 0.5 * (low + high);
  cell.robot_base.position = Eigen::Vector3d(middle.x(), low.y() - kBaseStandOff, 0.0);
  cell.robot_base.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
  const double near_y = low.y() - kBaseStandOff - kTableMargin;
  const double far_y = high.y() + kTableMargin;
  cell.table = SceneObject{"table",
                           ShapeType::kBox,
                           {high.x() - low.x() + 2.0 * kTableMargin, far_y - near_y, kTableThickness},
                           Pose{Eigen::Vector3d(middle.x(), 0.5 * (near_y + far_y), -0.5 * kTableThickness),
                                Eigen::Quaterniond::Identity()}};
  return cell;
}

ReplicaCase replicate_demonstration(const dataset::Demonstration& demonstration,
                                    const planner::PlanningContext& planning, controller::WorldKind world) {
  ReplicaCase result;
  result.demonstration = demonstration.id;
  result.task = std::string(dataset::task_info(demonstration.spec.task).name);
  try {
    const TaskPlan plan = analysis::analyze_demonstration(demonstration.poses, demonstration.id, demonstration.scene,
                                                          analysis::AnalysisParameters{})
                              .task_plan;
    const Workcell cell = demonstration_workcell(demonstration, plan);
    executive::SimulatedCell simulation(planning.model(), cell, world);
    executive::LocalPlanner planner(planning);
    executive::TaskExecutor executor(planning.model(), cell, planner, simulation, simulation);
    executive::ExecutionReport report = executor.run(plan, [&simulation](const NodeStatus& status) {
      if (status.state == NodeState::kRunning) simulation.begin_node(status.node_id, status.node_name);
    });
    result.executed = report.succeeded;
    result.failure = report.failure;
    const executive::ReplicaPhysics physics = simulation.physics(plan);
    // The placements are judged once the objects came to rest, as `showme run` judges them.
    (void)simulation.settle();
    if (auto settled = simulation.fresh_object_poses(std::chrono::milliseconds(0))) {
      report.final_object_poses = std::move(*settled);
    }
    result.placements = executive::check_placements(plan, report.final_object_poses, report.initial_object_poses);
    result.unplanned_contacts = physics.unplanned_contacts;
    result.slips = physics.slips;
  } catch (const Error& error) {
    result.failure = error.what();
  }
  if (result.failure.empty() && !result.succeeded()) {
    if (!result.slips.empty()) {
      result.failure = fmt::format("{} slipped in the hand", result.slips.front().object);
    } else if (!result.unplanned_contacts.empty()) {
      result.failure = fmt::format("unplanned contact {} - {}", result.unplanned_contacts.front().body_a,
                                   result.unplanned_contacts.front().body_b);
    } else {
      result.failure = "a placement outside 1 cm and 5 deg";
    }
  }
  return result;
}

std::string replica_table_markdown(const std::vector<ReplicaCase>& cases) {
  std::string table =
      "| task | demonstration | placements (error mm / deg) | unplanned contacts | slips | replicated |\n"
      "|---|---|---|---:|---:|---|\n";
  std::size_t replicated = 0;
  for (const ReplicaCase& replica : cases) {
    std::string placements;
    for (const auto& placement : replica.placements) {
      if (!placements.empty()) placements += "; ";
      placements += placement.placed
                        ? fmt::format("{} on {} {:.1f} / {:.1f}", placement.object, placement.target,
                                      placement.position_error_m * 1000.0, placement.yaw_error_rad / kDegree)
                        : fmt::format("{} on {} not placed", placement.object, placement.target);
    }
    if (placements.empty()) placements = "none";
    const bool ok = replica.succeeded();
    replicated += ok ? 1U : 0U;
    table += fmt::format("| {} | {} | {} | {} | {} | {} |\n", replica.task, replica.demonstration, placements,
                         replica.unplanned_contacts.size(), replica.slips.size(),
                         ok ? "yes" : fmt::format("no: {}", replica.failure));
  }
  table += fmt::format("\n{} of {} replicated.\n", replicated, cases.size());
  return table;
}

}  // namespace showme::evaluation
