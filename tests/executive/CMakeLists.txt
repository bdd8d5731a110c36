# The executive: Behavior Tree execution on the simulated Panda, and the paper's replica experiment
# (a demonstration's plan replayed in new arrangements of its objects).
set(_examples SHOWME_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
showme_add_test(test_executive_replica
  SOURCES test_replica.cpp
  DEPENDS showme::showme_executive showme::showme_analysis showme::showme_dataset
  DEFINITIONS ${_examples}
  LABELS slow TIMEOUT 600)

# A lost planner waited for, and an executive restarted from its progress file.
showme_add_test(test_executive_recovery
  SOURCES test_recovery.cpp
  DEPENDS showme::showme_executive showme::showme_analysis showme_test_support
  DEFINITIONS ${_examples}
  LABELS slow TIMEOUT 600)

showme_add_test(test_executive_run_command
  SOURCES test_run_command.cpp
  DEPENDS showme_test_support showme::showme_planner nlohmann_json::nlohmann_json
  RUNS showme
  DEFINITIONS ${_examples}
  LABELS process TIMEOUT 600)

showme_add_test(test_executive_executed_trajectories
  SOURCES test_executed_trajectories.cpp
  DEPENDS showme::showme_executive)

showme_add_test(test_executive_placement_check
  SOURCES test_placement_check.cpp
  DEPENDS showme::showme_executive)

# Strict input files, `showme check` and the same checks at the start of `showme run`.
showme_add_test(test_executive_check_command
  SOURCES test_check_command.cpp
  DEPENDS showme_test_support fmt::fmt
  RUNS showme
  DEFINITIONS ${_examples}
  LABELS process TIMEOUT 600)

# Settling before the placements are judged, and the physics of a replica per node.
showme_add_test(test_executive_settling
  SOURCES test_settling.cpp
  DEPENDS showme::showme_executive)
showme_add_test(test_executive_replica_physics
  SOURCES test_replica_physics.cpp
  DEPENDS showme::showme_executive)
# A slipped or dropped object fails its node.
showme_add_test(test_executive_physical_success
  SOURCES test_physical_success.cpp
  DEPENDS showme::showme_executive showme::showme_analysis
  DEFINITIONS ${_examples}
  LABELS slow)
# The grasp asked for when the held object is later brought against something.
showme_add_test(test_executive_grasp_choice
  SOURCES test_grasp_choice.cpp
  DEPENDS showme::showme_executive)
