# showme-controller: the DDS controller service, showme_controller's ControllerService with DDS
# ports (the library itself knows no DDS).
showme_add_executable(showme-controller
  SOURCES main.cpp dds_ports.cpp
  DEPENDS showme::showme_controller showme::showme_dds CLI11::CLI11 spdlog::spdlog fmt::fmt)
