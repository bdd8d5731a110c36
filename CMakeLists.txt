cmake_minimum_required(VERSION 3.25)
project(showme VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Robot programs from one RGB video of a manual task")

# idlc emits C, so C is enabled beside C++.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every binary lands in build/bin, whatever the preset's binary directory.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# CI sets CI=true: warnings become errors there, for the project's own code only.
if(DEFINED ENV{CI} AND "$ENV{CI}")
  set(_showme_werror_default ON)
else()
  set(_showme_werror_default OFF)
endif()
option(SHOWME_WERROR "Treat warnings in showme's own code as errors" ${_showme_werror_default})
option(SHOWME_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SHOWME_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHOWME_FUZZ "Instrument showme's code for libFuzzer and build the fuzz harnesses (Clang only)" OFF)
# libFuzzer and -fsanitize=fuzzer-no-link exist only in Clang; gcc would fail on the first file.
if(SHOWME_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SHOWME_FUZZ=ON needs Clang (libFuzzer), but the C++ compiler is "
    "${CMAKE_CXX_COMPILER_ID}: configure with the fuzz preset (cmake --preset fuzz) or "
    "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(showme_target_defaults)
include(GNUInstallDirs)

find_package(CycloneDDS REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)

set(SHOWME_LOOPBACK_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/deploy/cyclonedds/loopback.xml)

add_subdirectory(idl)
add_subdirectory(services)
add_subdirectory(planner)

if(SHOWME_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Package config so that other C++ tools can find_package(showme).
include(CMakePackageConfigHelpers)
install(EXPORT showmeTargets NAMESPACE showme:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/showme)
configure_package_config_file(cmake/showmeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/showmeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/showme)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/showmeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/showmeConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/showmeConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/showme)
install(DIRECTORY idl/ DESTINATION ${CMAKE_INSTALL_DATADIR}/showme/idl FILES_MATCHING PATTERN "*.idl")
install(DIRECTORY deploy/cyclonedds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/showme/cyclonedds)
