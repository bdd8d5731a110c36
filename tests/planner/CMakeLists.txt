# The planner library: the robot model and kinematics, collision checking, planning.
foreach(_unit
    robot_model
    inverse_kinematics
    time_parameterization
    cartesian_path)
  add_executable(test_planner_${_unit} test_${_unit}.cpp)
  target_link_libraries(test_planner_${_unit} PRIVATE showme::showme_planner GTest::gtest_main)
  showme_target_defaults(test_planner_${_unit})
  gtest_discover_tests(test_planner_${_unit})
endforeach()

# Collision checking (FCL directly too: the broad phase is compared with brute force) and the
# MotionBenchMaker reader, on the problems in shared/benchmarks beside the clone (skipped without).
if(NOT DEFINED SHOWME_BENCHMARKS_DIR)
  set(SHOWME_BENCHMARKS_DIR "${CMAKE_SOURCE_DIR}/../shared/benchmarks")
endif()
cmake_path(ABSOLUTE_PATH SHOWME_BENCHMARKS_DIR NORMALIZE)
foreach(_unit collision_world motion_bench_maker motion_certificate)
  add_executable(test_planner_${_unit} test_${_unit}.cpp)
  target_link_libraries(test_planner_${_unit} PRIVATE showme::showme_planner fcl GTest::gtest_main)
  target_compile_definitions(test_planner_${_unit} PRIVATE SHOWME_BENCHMARKS_DIR="${SHOWME_BENCHMARKS_DIR}")
  showme_target_defaults(test_planner_${_unit})
  gtest_discover_tests(test_planner_${_unit} PROPERTIES TIMEOUT 300)
endforeach()

# Primitive planning: pick and place on random tabletop layouts (planner issue, acceptance 4).
add_executable(test_planner_primitive_planner test_primitive_planner.cpp)
target_link_libraries(test_planner_primitive_planner PRIVATE showme::showme_planner GTest::gtest_main)
showme_target_defaults(test_planner_primitive_planner)
gtest_discover_tests(test_planner_primitive_planner PROPERTIES TIMEOUT 600)

# The planner service across processes: real DDS on a private domain over loopback.
add_executable(test_planner_service test_planner_service.cpp)
target_link_libraries(test_planner_service PRIVATE showme::showme_dds showme::showme_planner showme_test_support GTest::gtest_main)
target_compile_definitions(test_planner_service PRIVATE SHOWME_PLANNER_BINARY="$<TARGET_FILE:showme-planner>")
add_dependencies(test_planner_service showme-planner)
showme_target_defaults(test_planner_service)
gtest_discover_tests(test_planner_service
  PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${SHOWME_LOOPBACK_CONFIG}" TIMEOUT 300)
