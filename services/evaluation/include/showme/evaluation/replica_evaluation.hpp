// The replica experiment over generated demonstrations, end to end: each demonstration's plan,
// analysed from its poses, executed by the simulated Panda (in the world chosen) standing before
// the demonstration's own first arrangement, and every placement judged against the demonstrated
// relative pose (`showme eval --replica`, docs/results.md).
#pragma once

#include <string>
#include <vector>

#include "showme/controller/robot_simulation.hpp"
#include "showme/core/workcell.hpp"
#include "showme/dataset/demonstration_generator.hpp"
#include "showme/executive/placement_check.hpp"
#include "showme/planner/planning_context.hpp"

namespace showme::evaluation {

// A placement passes within these of the demonstrated relative pose (the paper's replica criterion).
inline constexpr double kReplicaPositionTolerance = 0.01;  // m
inline constexpr double kReplicaYawToleranceDeg = 5.0;

struct ReplicaCase {
  std::string demonstration;  // e.g. "kitchen_toast_s01_r1"
  std::string task;           // e.g. "toast"
  bool executed{false};       // every node of the tree succeeded
  std::string failure;        // the first reason it did not replicate; empty when it did
  std::vector<executive::PlacementError> placements;
  std::vector<controller::ContactEvent> unplanned_contacts;
  std::vector<controller::SlipEvent> slips;
  // Executed, every placement (if it places anything) within the tolerances, no unplanned contact
  // and no slip.
  [[nodiscard]] bool succeeded() const;
};

// The demonstration's objects where they stood at its first frame, on a table around them, with
// the Panda 0.2 m before the nearest of them, facing them; an object something is put inside
// (a placement's relative position below the target's top and within its footprint) is an open
// box with a 1 cm wall, one something is put beside (a glass against another) is not.
[[nodiscard]] Workcell demonstration_workcell(const dataset::Demonstration& demonstration, const TaskPlan& plan);

// Analyses `demonstration`'s poses (default parameters), then executes the plan in `world` and
// judges it. A failure anywhere (no plan, a refused motion, a slip) is a failed case with its reason.
[[nodiscard]] ReplicaCase replicate_demonstration(const dataset::Demonstration& demonstration,
                                                  const planner::PlanningContext& planning,
                                                  controller::WorldKind world);

// The table of docs/results.md: task, demonstration, placements with their errors, contacts,
// slips, success; then the count "N of M replicated".
[[nodiscard]] std::string replica_table_markdown(const std::vector<ReplicaCase>& cases);

}  // namespace showme::evaluation
