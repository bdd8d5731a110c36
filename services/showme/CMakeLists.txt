showme_add_executable(showme
  SOURCES
    main.cpp
    dds_check_command.cpp
  DEPENDS showme::showme_dds CLI11::CLI11)
