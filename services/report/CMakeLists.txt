# showme_report: the visual report of a demonstration — self-contained HTML with SVG charts
# drawn by the project (no plotting library, no script, nothing fetched when it is opened).
showme_add_library(showme_report
  SOURCES
    src/analysis_report.cpp
    src/behavior_tree_diagram.cpp
    src/svg_chart.cpp
  PUBLIC_DEPENDS
    showme::showme_analysis
    showme::showme_bt
  PRIVATE_DEPENDS
    fmt::fmt)
