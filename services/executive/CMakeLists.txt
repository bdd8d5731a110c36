# showme_executive: ticks a task plan's Behavior Tree and runs each action node as plan-then-move
# against a planner, a robot and an observer of the objects; their in-process implementations (the
# planner library and the simulated Panda) for `showme run`. No DDS here: the executive service
# provides the DDS clients.
showme_add_library(showme_executive
  SOURCES
    src/executed_trajectories.cpp
    src/execution_progress.cpp
    src/execution_report_json.cpp
    src/grasp_choice.cpp
    src/placement_check.cpp
    src/replica_physics.cpp
    src/settling.cpp
    src/simulated_cell.cpp
    src/task_executor.cpp
    src/task_plan_file.cpp
  PUBLIC_DEPENDS
    showme::showme_core
    showme::showme_controller
    showme::showme_planner
    nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS
    showme::showme_bt
    fmt::fmt
    spdlog::spdlog)
add_subdirectory(service)
