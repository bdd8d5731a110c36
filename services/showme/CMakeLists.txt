showme_add_executable(showme
  SOURCES
    main.cpp
    analyze_command.cpp
    bench_command.cpp
    dds_check_command.cpp
  DEPENDS showme::showme_analysis showme::showme_dds CLI11::CLI11)
