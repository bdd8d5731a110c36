# showme_dataset: synthetic demonstrations of the paper's ten tasks with their ground truth, the
# benchmark definitions that list them, and the segmentation.json reader that scoring needs.
showme_add_library(showme_dataset
  SOURCES
    src/benchmark_definition.cpp
    src/demonstration_generator.cpp
    src/demonstration_writer.cpp
    src/motion_script.cpp
    src/sensor_noise.cpp
    src/subject_habits.cpp
    src/task_catalog.cpp
    src/task_scripts.cpp
  PUBLIC_DEPENDS showme::showme_core nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS yaml-cpp fmt::fmt)
