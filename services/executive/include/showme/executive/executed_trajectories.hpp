// The robot's motion as it was executed, per node of the Behavior Tree: the arm's joint positions
// and the finger width at a fixed rate of the robot's own clock, so that a replica can be replayed
// in another tool (replica.json's "executed_trajectories", docs/formats.md). Whoever watches the
// robot's states feeds the recorder; whoever ticks the tree tells it which node runs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/trajectory.hpp"

namespace showme::executive {

struct ExecutedSample {
  double time_s{0.0};  // the robot's clock (JointState::time_s)
  std::vector<double> positions;
  double gripper_width{0.0};
};

// The samples of one node, in time order: each of its motions (the fingers', the arm's) from its
// first state to its last.
struct ExecutedTrajectory {
  std::uint32_t node_id{0};
  std::string node_name;
  std::vector<std::string> joint_names;
  std::vector<ExecutedSample> samples;
};

// Not thread safe: one thread feeds it and reads it.
class ExecutedTrajectoryRecorder {
 public:
  // Keeps the first state of every period of 1/rate_hz of robot time (the periods start at time
  // zero, so states fed at that rate are all kept) and the last state of every motion. Throws InvalidInputError for a
  // rate that is not positive.
  explicit ExecutedTrajectoryRecorder(double rate_hz = 100.0);

  // The states from now on belong to node `node_id` (again, when it ran before: its samples go on);
  // a new node's first state is kept whenever it comes.
  void begin_node(std::uint32_t node_id, const std::string& node_name);
  // A state of the robot during a motion: kept when it is due. States outside a node are dropped.
  void sample(const JointState& state);
  // The motion ended in `state`: kept unless it was the last one kept.
  void end_motion(const JointState& state);

  // The nodes that moved the robot, in the order they first did.
  [[nodiscard]] const std::vector<ExecutedTrajectory>& trajectories() const { return trajectories_; }

 private:
  void keep(const JointState& state);

  double period_s_;
  std::optional<std::uint32_t> node_id_;
  std::string node_name_;
  std::vector<ExecutedTrajectory> trajectories_;
  std::optional<double> last_kept_s_;
};

}  // namespace showme::executive
