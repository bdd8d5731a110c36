# showme-planner: the DDS planner service over showme_planner (the library itself knows no DDS).
showme_add_executable(showme-planner
  SOURCES main.cpp
  DEPENDS showme::showme_planner showme::showme_dds CLI11::CLI11 spdlog::spdlog fmt::fmt)
