# showme_core: the plain C++ domain types every component shares, and showme::Error.
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
showme_add_library(showme_core
  SOURCES
    src/pose.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  PUBLIC_DEPENDS Eigen3::Eigen)
