# The simulated Panda: the trajectory checks, 1 kHz execution and the gripper, the tabletop world
# (pick and place with the primitive planner's trajectories).
foreach(_unit trajectory_validator simulated_panda simulated_world)
  add_executable(test_controller_${_unit} test_${_unit}.cpp)
  target_link_libraries(test_controller_${_unit} PRIVATE showme::showme_controller GTest::gtest_main)
  showme_target_defaults(test_controller_${_unit})
  gtest_discover_tests(test_controller_${_unit} PROPERTIES TIMEOUT 300)
endforeach()
