// The recorder of executed trajectories: one state per period of robot time on a grid from zero,
// the last state of every motion, and each node's samples apart, with hand-worked instants.
#include <gtest/gtest.h>

#include <vector>

#include "showme/core/error.hpp"
#include "showme/executive/executed_trajectories.hpp"

namespace showme::executive {
namespace {

// A state at 1 kHz tick `tick`, its one joint at tick / 1000 rad and the fingers at tick mm.
JointState state_at(int tick) {
  JointState state;
  state.robot = "panda";
  state.time_s = tick * 0.001;
  state.names = {"joint1"};
  state.positions = {tick * 0.001};
  state.gripper_width = tick * 0.001;
  return state;
}

std::vector<double> times_of(const ExecutedTrajectory& trajectory) {
  std::vector<double> times;
  for (const auto& sample : trajectory.samples) times.push_back(sample.time_s);
  return times;
}

TEST(ExecutedTrajectoryRecorder, KeepsOneStateAPeriodAndTheLastOfEachMotion) {
  ExecutedTrajectoryRecorder recorder(100.0);
  recorder.sample(state_at(0));  // before any node: nobody's
  recorder.begin_node(2, "move_to(cup_1)");
  // A motion from tick 3 to tick 25, fed at 1 kHz: 3 (its first), 10, 20, and 25 (its last).
  for (int tick = 3; tick <= 25; ++tick) recorder.sample(state_at(tick));
  recorder.end_motion(state_at(25));
  // A second motion of the same node from where the first ended: 25 is kept already, 30 is due.
  for (int tick = 25; tick <= 31; ++tick) recorder.sample(state_at(tick));
  recorder.end_motion(state_at(31));
  recorder.begin_node(3, "grasp(cup_1)");
  recorder.sample(state_at(31));  // the next node starts on the same instant, and keeps it
  recorder.end_motion(state_at(31));

  const auto& trajectories = recorder.trajectories();
  ASSERT_EQ(trajectories.size(), 2U);
  EXPECT_EQ(trajectories[0].node_id, 2U);
  EXPECT_EQ(trajectories[0].node_name, "move_to(cup_1)");
  EXPECT_EQ(trajectories[0].joint_names, std::vector<std::string>{"joint1"});
  const std::vector<double> first{0.003, 0.010, 0.020, 0.025, 0.030, 0.031};
  ASSERT_EQ(times_of(trajectories[0]).size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_NEAR(times_of(trajectories[0])[i], first[i], 1e-12) << i;
  EXPECT_DOUBLE_EQ(trajectories[0].samples[1].positions[0], 0.010);
  EXPECT_DOUBLE_EQ(trajectories[0].samples[1].gripper_width, 0.010);
  EXPECT_EQ(trajectories[1].node_id, 3U);
  ASSERT_EQ(trajectories[1].samples.size(), 1U);
  EXPECT_NEAR(trajectories[1].samples[0].time_s, 0.031, 1e-12);
}

TEST(ExecutedTrajectoryRecorder, StatesFedAtItsRateAreAllKept) {
  ExecutedTrajectoryRecorder recorder(100.0);
  recorder.begin_node(0, "release");
  for (int tick = 0; tick <= 1000; tick += 10) recorder.sample(state_at(tick));
  ASSERT_EQ(recorder.trajectories().size(), 1U);
  EXPECT_EQ(recorder.trajectories()[0].samples.size(), 101U);
}

TEST(ExecutedTrajectoryRecorder, RefusesARateThatIsNotPositive) {
  EXPECT_THROW(ExecutedTrajectoryRecorder(0.0), InvalidInputError);
  EXPECT_THROW(ExecutedTrajectoryRecorder(-100.0), InvalidInputError);
}

}  // namespace
}  // namespace showme::executive
