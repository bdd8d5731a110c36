# showme_planner: the Panda model (URDF, forward and inverse kinematics), FCL collision checking,
# OMPL planning and time parameterization. No DDS here: the planner service wraps this library.
find_package(urdfdom REQUIRED)
find_package(ompl REQUIRED)
# FCL 0.7 (Debian's libfcl-dev) for collision checking; libccd and octomap come with its target.
find_package(fcl REQUIRED)
# Qhull (Debian's libqhull-dev) for the convex hulls of collision meshes.
find_package(Qhull REQUIRED)

showme_add_library(showme_planner
  SOURCES
    src/allowed_collisions.cpp
    src/cartesian_path.cpp
    src/collision_queries.cpp
    src/collision_shapes.cpp
    src/collision_world.cpp
    src/inverse_kinematics.cpp
    src/motion_bench_maker.cpp
    src/motion_certificate.cpp
    src/motion_planner.cpp
    src/planning_context.cpp
    src/primitive_planner.cpp
    src/request_support.cpp
    src/robot_model.cpp
    src/self_collision_model.cpp
    src/time_parameterization.cpp
    src/trajectory_timing.cpp
    src/triangle_mesh.cpp
    src/workcell_export.cpp
  PUBLIC_DEPENDS
    showme::showme_core
    Eigen3::Eigen
  PRIVATE_DEPENDS
    urdfdom::urdfdom_model
    yaml-cpp
    fmt::fmt
    fcl
    Qhull::qhull_r)

# The collision checks and the certificate run millions of small fixed-size Eigen operations per
# plan; -O3 inlines and unrolls them (same results: no fast-math). The transforms they compose
# most are written out (detail/rigid_transform.hpp), so the executables' link cannot swap in an
# instance built at -O2.
target_compile_options(showme_planner PRIVATE $<$<OR:$<CONFIG:Release>,$<CONFIG:RelWithDebInfo>>:-O3>)

# RobotModel::panda() finds the URDF and limits file in the source tree when run from a build, in
# $SHOWME_DATA_DIR/planner, beside the binary (<bin>/../share/showme/planner) or under the prefix.
target_compile_definitions(showme_planner PRIVATE
  SHOWME_PLANNER_SOURCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/urdf"
  SHOWME_PLANNER_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/showme/planner")
# OMPL 1.5's package config gives variables, not a target; its headers are not ours to warn about.
target_include_directories(showme_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(showme_planner PRIVATE ${OMPL_LIBRARIES})
install(DIRECTORY urdf/ DESTINATION ${CMAKE_INSTALL_DATADIR}/showme/planner)

# The planner service: showme_planner over DDS request/reply.
add_subdirectory(service)
