# showme-perception: the DDS service over showme_perception (the library itself knows no DDS).
showme_add_executable(showme-perception
  SOURCES main.cpp dds_ports.cpp
  DEPENDS showme::showme_perception showme::showme_dds CLI11::CLI11 spdlog::spdlog fmt::fmt)
