# The simulated Panda: the trajectory checks, 1 kHz execution and the gripper, the tabletop world
# (pick and place with the primitive planner's trajectories).
foreach(_unit trajectory_validator simulated_panda simulated_world)
  add_executable(test_controller_${_unit} test_${_unit}.cpp)
  target_link_libraries(test_controller_${_unit} PRIVATE showme::showme_controller GTest::gtest_main)
  showme_target_defaults(test_controller_${_unit})
  gtest_discover_tests(test_controller_${_unit} PROPERTIES TIMEOUT 300)
endforeach()

# The controller's state file, and a simulation restored from it.
add_executable(test_controller_simulation_state test_simulation_state.cpp)
target_link_libraries(test_controller_simulation_state PRIVATE showme::showme_controller showme_test_support GTest::gtest_main)
showme_target_defaults(test_controller_simulation_state)
gtest_discover_tests(test_controller_simulation_state PROPERTIES TIMEOUT 300)

# The real-time tick clock of the controller service (on made-up time points, no wall clock).
add_executable(test_controller_tick_clock test_tick_clock.cpp)
target_link_libraries(test_controller_tick_clock PRIVATE showme::showme_controller GTest::gtest_main)
showme_target_defaults(test_controller_tick_clock)
gtest_discover_tests(test_controller_tick_clock)

# The controller service across processes: real DDS on a private domain over loopback, the
# workcells of the bundled demonstration.
add_executable(test_controller_service test_controller_service.cpp)
target_link_libraries(test_controller_service PRIVATE
  showme::showme_controller showme::showme_dds showme_test_support GTest::gtest_main)
target_compile_definitions(test_controller_service PRIVATE
  SHOWME_CONTROLLER_BINARY="$<TARGET_FILE:showme-controller>"
  SHOWME_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_controller_service showme-controller)
showme_target_defaults(test_controller_service)
gtest_discover_tests(test_controller_service
  PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${SHOWME_LOOPBACK_CONFIG}" TIMEOUT 300)

# The controller service's logic on in-memory ports and a stepped clock: the arm hold when the
# commander's writer is lost, commands for other robots, shutdown.
showme_add_test(test_controller_service_logic
  SOURCES test_controller_service_logic.cpp
  DEPENDS showme::showme_controller
  LABELS unit)
