#include "showme/executive/executed_trajectories.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "showme/core/error.hpp"

namespace showme::executive {
namespace {

// States are stamped in whole control ticks: a state a hair early on its period is still due.
constexpr double kTimeTolerance_s = 1e-6;

// The period of robot time that `time_s` falls in: one state is kept per period, the first.
double slot_of(double time_s, double period_s) { return std::floor(time_s / period_s + kTimeTolerance_s); }

}  // namespace

ExecutedTrajectoryRecorder::ExecutedTrajectoryRecorder(double rate_hz) : period_s_(1.0 / rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    throw InvalidInputError(fmt::format("the rate of executed trajectories must be positive, not {}", rate_hz));
}

void ExecutedTrajectoryRecorder::begin_node(std::uint32_t node_id, const std::string& node_name) {
  // A node's samples start with its own first state, even one its predecessor ended on.
  if (node_id_ != node_id) last_kept_s_.reset();
  node_id_ = node_id;
  node_name_ = node_name;
}

void ExecutedTrajectoryRecorder::sample(const JointState& state) {
  if (last_kept_s_ && slot_of(state.time_s, period_s_) <= slot_of(*last_kept_s_, period_s_)) return;
  keep(state);
}

void ExecutedTrajectoryRecorder::end_motion(const JointState& state) {
  if (last_kept_s_ && std::abs(state.time_s - *last_kept_s_) < kTimeTolerance_s) return;
  keep(state);
}

void ExecutedTrajectoryRecorder::keep(const JointState& state) {
  if (!node_id_) return;
  auto node = std::find_if(trajectories_.begin(), trajectories_.end(),
                           [this](const ExecutedTrajectory& trajectory) { return trajectory.node_id == *node_id_; });
  if (node == trajectories_.end()) {
    trajectories_.push_back({*node_id_, node_name_, state.names, {}});
    node = std::prev(trajectories_.end());
  }
  node->samples.push_back({state.time_s, state.positions, state.gripper_width});
  last_kept_s_ = state.time_s;
}

}  // namespace showme::executive
