# The planner library: the robot model and kinematics, collision checking, planning.
foreach(_unit robot_model inverse_kinematics time_parameterization cartesian_path)
  showme_add_test(test_planner_${_unit} SOURCES test_${_unit}.cpp DEPENDS showme::showme_planner)
endforeach()

# Collision checking (FCL directly too: the broad phase is compared with brute force) and the
# MotionBenchMaker reader, on the problems in shared/benchmarks beside the clone (skipped without).
if(NOT DEFINED SHOWME_BENCHMARKS_DIR)
  set(SHOWME_BENCHMARKS_DIR "${CMAKE_SOURCE_DIR}/../shared/benchmarks")
endif()
cmake_path(ABSOLUTE_PATH SHOWME_BENCHMARKS_DIR NORMALIZE)
foreach(_unit collision_world motion_bench_maker motion_certificate)
  showme_add_test(test_planner_${_unit}
    SOURCES test_${_unit}.cpp
    DEPENDS showme::showme_planner fcl
    DEFINITIONS SHOWME_BENCHMARKS_DIR="${SHOWME_BENCHMARKS_DIR}"
    LABELS slow TIMEOUT 300)
endforeach()

# Primitive planning: pick and place on random tabletop layouts.
showme_add_test(test_planner_primitive_planner
  SOURCES test_primitive_planner.cpp DEPENDS showme::showme_planner LABELS slow TIMEOUT 600)

# The planner service across processes: real DDS on a private domain over loopback.
showme_add_test(test_planner_service
  SOURCES test_planner_service.cpp
  DEPENDS showme::showme_dds showme::showme_planner showme_test_support
  RUNS showme-planner
  LABELS dds process)

# The robot and a workcell exported as URDF (read back with urdfdom) and MJCF (parsed as XML, and
# loaded by MuJoCo where libmujoco-dev is installed: deploy/install-deps.sh installs it).
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
# Debian's mujocoConfig.cmake names /usr/include/libqhull_r, which nothing installs with it: the
# header and the library are found directly.
find_path(SHOWME_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(SHOWME_MUJOCO_LIBRARY mujoco)
set(_export_depends showme::showme_planner showme_test_support urdfdom::urdfdom_model tinyxml2::tinyxml2)
set(_export_definitions "")
if(SHOWME_MUJOCO_INCLUDE_DIR AND SHOWME_MUJOCO_LIBRARY)
  list(APPEND _export_depends ${SHOWME_MUJOCO_LIBRARY})
  set(_export_definitions SHOWME_HAVE_MUJOCO=1)
endif()
showme_add_test(test_planner_workcell_export
  SOURCES test_workcell_export.cpp DEPENDS ${_export_depends} DEFINITIONS ${_export_definitions})
if(SHOWME_MUJOCO_INCLUDE_DIR AND SHOWME_MUJOCO_LIBRARY)
  target_include_directories(test_planner_workcell_export SYSTEM PRIVATE ${SHOWME_MUJOCO_INCLUDE_DIR})
endif()

# The Panda's collision shapes against its collision meshes, in shared/reference beside the clone
# (skipped without).
if(NOT DEFINED SHOWME_REFERENCE_DIR)
  set(SHOWME_REFERENCE_DIR "${CMAKE_SOURCE_DIR}/../shared/reference")
endif()
cmake_path(ABSOLUTE_PATH SHOWME_REFERENCE_DIR NORMALIZE)
showme_add_test(test_planner_collision_geometry
  SOURCES test_collision_geometry.cpp
  DEPENDS showme::showme_planner urdfdom::urdfdom_model
  DEFINITIONS SHOWME_REFERENCE_DIR="${SHOWME_REFERENCE_DIR}")
