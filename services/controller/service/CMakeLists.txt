# showme-controller: the DDS controller service over showme_controller (the library itself knows no DDS).
showme_add_executable(showme-controller
  SOURCES main.cpp
  DEPENDS showme::showme_controller showme::showme_dds CLI11::CLI11 spdlog::spdlog fmt::fmt)
