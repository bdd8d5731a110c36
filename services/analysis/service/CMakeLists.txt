# showme-analysis: the DDS analysis service over showme_analysis (the library itself knows no DDS).
showme_add_executable(showme-analysis
  SOURCES main.cpp
  DEPENDS showme::showme_analysis showme::showme_dds CLI11::CLI11 spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json)
