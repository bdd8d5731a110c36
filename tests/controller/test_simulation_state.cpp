// The controller's state file: the arm, the fingers, the objects and the held one written and read
// back exactly, a simulation restored from it carrying on (the held cube let go when the fingers
// open), and a file or state that does not fit refused with what is wrong.
#include <gtest/gtest.h>

#include <fstream>

#include "controller_fixtures.hpp"
#include "showme/controller/simulation_state.hpp"
#include "showme/core/error.hpp"
#include "temporary_directory.hpp"

namespace showme::controller {
namespace {

using testing::open_hand;
using testing::panda;
using testing::ready;
using testing::run_until_idle;

// A 3 cm cube held up between the open fingers at the ready pose, and a tray on the table.
SimulatedWorld cube_world() {
  const Eigen::Isometry3d tip = panda().tip_pose(ready());
  return SimulatedWorld({{"cube", ShapeType::kBox, {0.03, 0.03, 0.03}, Pose::from_isometry(tip)},
                         {"tray",
                          ShapeType::kBox,
                          {0.2, 0.14, 0.02},
                          Pose{Eigen::Vector3d(0.5, -0.2, 0.01), Eigen::Quaterniond::Identity()}}});
}

// The cube gripped, then the arm moved a little (so positions differ from the ready pose).
SimulatedPanda holding_the_cube() {
  SimulatedPanda robot(panda(), ready(), cube_world());
  EXPECT_EQ(robot.move_gripper({"panda", 1, GripperAction::kMove, 0.01, 0.1, 20.0}).outcome,
            TrajectoryOutcome::kAccepted);
  run_until_idle(robot);
  EXPECT_EQ(robot.world().held(), "cube");
  return robot;
}

TEST(SimulationState, WrittenAndReadBackExactly) {
  const ::showme::testing::TemporaryDirectory dir("showme_simulation_state");
  const SimulatedPanda robot = holding_the_cube();
  auto state = simulation_state_of(robot, "panda");
  state.world_frame = 1234;
  write_simulation_state(dir.path() / "state.json", state);
  const auto read = read_simulation_state(dir.path() / "state.json");
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->robot, "panda");
  EXPECT_EQ(read->positions, state.positions);
  EXPECT_EQ(read->gripper_width, state.gripper_width);
  EXPECT_EQ(read->objects, state.objects);
  EXPECT_EQ(read->held, std::optional<std::string>("cube"));
  EXPECT_EQ(read->held_in_tip, state.held_in_tip);
  EXPECT_EQ(read->world_frame, 1234U);
  EXPECT_FALSE(read_simulation_state(dir.path() / "absent.json").has_value()) << "no file: a fresh start";
}

TEST(SimulationState, ARestoredSimulationHoldsTheCubeAndLetsItGoWhenTheFingersOpen) {
  const SimulatedPanda before = holding_the_cube();
  const auto state = simulation_state_of(before, "panda");
  SimulatedPanda robot = restore_simulation(panda(), cube_world(), state, {});
  EXPECT_EQ(robot.positions(), before.positions());
  EXPECT_EQ(robot.gripper_width(), before.gripper_width());
  EXPECT_EQ(robot.world().held(), "cube");
  EXPECT_EQ(robot.world().object_poses(), before.world().object_poses());
  ASSERT_EQ(robot.move_gripper({"panda", 2, GripperAction::kMove, open_hand(), 0.1, 20.0}).outcome,
            TrajectoryOutcome::kAccepted);
  run_until_idle(robot);
  EXPECT_FALSE(robot.world().held()) << "the fingers were on the cube: opening lets it go";
  EXPECT_NEAR(robot.world().object("cube").pose.position.z(), 0.015, 1e-12) << "dropped onto the table";
}

TEST(SimulationState, AStateThatDoesNotFitTheWorkcellIsRefused) {
  auto state = simulation_state_of(holding_the_cube(), "panda");
  state.objects.pop_back();  // the tray
  EXPECT_THROW((void)restore_simulation(panda(), cube_world(), state, {}), InvalidInputError);
  state = simulation_state_of(holding_the_cube(), "panda");
  state.objects.push_back({"vase", Pose{}});
  EXPECT_THROW((void)restore_simulation(panda(), cube_world(), state, {}), InvalidInputError);
  state = simulation_state_of(holding_the_cube(), "panda");
  state.positions.pop_back();
  EXPECT_THROW((void)restore_simulation(panda(), cube_world(), state, {}), InvalidInputError);
}

TEST(SimulationState, AMalformedFileIsNamedWithWhatIsWrong) {
  const ::showme::testing::TemporaryDirectory dir("showme_simulation_state_bad");
  const auto expect_refused = [&](const std::string& contents, const std::string& problem) {
    const auto path = dir.path() / "state.json";
    std::ofstream(path) << contents;
    try {
      (void)read_simulation_state(path);
      ADD_FAILURE() << "accepted: " << contents;
    } catch (const InvalidInputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(path.string()), std::string::npos) << message;
      EXPECT_NE(message.find(problem), std::string::npos) << message;
    }
  };
  expect_refused("{bad", "not JSON");
  expect_refused(R"({"version": 2})", "version 1");
  expect_refused(R"({"version": 1, "positions": [0, null], "gripper_width": 0.08, "objects": []})", "finite numbers");
  expect_refused(R"({"version": 1, "positions": [], "gripper_width": 0.08, "objects": [{"name": "cube",
                  "position": [0, 0, 0], "orientation": [0, 0, 0, 2]}]})",
                 "not a unit quaternion");
}

}  // namespace
}  // namespace showme::controller
