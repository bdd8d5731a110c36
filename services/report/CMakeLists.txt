# showme_report: the visual report of a demonstration — self-contained HTML with SVG charts
# drawn by the project (no plotting library, no script, nothing fetched when it is opened), with
# keyframes of the video drawn by OpenCV and the replica from its record.
showme_add_library(showme_report
  SOURCES
    src/analysis_report.cpp
    src/behavior_tree_diagram.cpp
    src/keyframes.cpp
    src/replica_section.cpp
    src/svg_chart.cpp
  PUBLIC_DEPENDS
    showme::showme_analysis
    showme::showme_bt
    showme::showme_perception
    nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS
    fmt::fmt)
