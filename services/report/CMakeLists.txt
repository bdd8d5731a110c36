# showme_report: the visual report of a demonstration — self-contained HTML with SVG charts
# drawn by the project (no plotting library, no script, nothing fetched when it is opened).
showme_add_library(showme_report
  SOURCES
    src/analysis_report.cpp
    src/svg_chart.cpp
  PUBLIC_DEPENDS
    showme::showme_analysis
  PRIVATE_DEPENDS
    showme::showme_bt
    fmt::fmt)
