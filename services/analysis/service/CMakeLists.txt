# showme-analysis: the DDS analysis service, showme_analysis's AnalysisService with DDS ports (the
# library itself knows no DDS).
showme_add_executable(showme-analysis
  SOURCES main.cpp dds_ports.cpp
  DEPENDS showme::showme_analysis showme::showme_dds CLI11::CLI11 fmt::fmt)
