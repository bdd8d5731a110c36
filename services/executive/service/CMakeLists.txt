# showme-executive: the executive service — showme_executive with DDS clients for the planner, the
# controller and the objects' poses.
showme_add_executable(showme-executive
  SOURCES main.cpp dds_clients.cpp
  DEPENDS showme::showme_executive showme::showme_bt showme::showme_dds CLI11::CLI11 spdlog::spdlog fmt::fmt)
