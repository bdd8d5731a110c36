# Another vendor against showme: fastddsgen compiles every IDL file without -cs (identifiers must
# then be unique ignoring case, as OMG IDL 4.2 requires), and a Fast DDS program built on what it
# generates reads showme-analysis's scene graphs and calls showme-planner. The parent has found
# Fast DDS (fastrtps) and SHOWME_FASTDDSGEN.

set(_idl_dir ${PROJECT_SOURCE_DIR}/idl)
set(_generated_dir ${CMAKE_CURRENT_BINARY_DIR}/fastdds_types)
file(GLOB _idl_files CONFIGURE_DEPENDS ${_idl_dir}/*.idl)
set(_generated_sources)
foreach(_idl IN LISTS _idl_files)
  get_filename_component(_name ${_idl} NAME_WE)
  set(_sources ${_generated_dir}/${_name}.cxx ${_generated_dir}/${_name}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${_sources} ${_generated_dir}/${_name}.h ${_generated_dir}/${_name}PubSubTypes.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_generated_dir}
    COMMAND ${SHOWME_FASTDDSGEN} -replace -d ${_generated_dir} -I ${_idl_dir} ${_idl}
    # Any IDL file may include another.
    DEPENDS ${_idl_files}
    COMMENT "fastddsgen ${_name}.idl (case-insensitive, as OMG IDL 4.2)"
    VERBATIM)
  list(APPEND _generated_sources ${_sources})
endforeach()

# Generated code: not held to the project's warnings.
add_library(interop_fastdds_types STATIC ${_generated_sources})
target_include_directories(interop_fastdds_types SYSTEM PUBLIC ${_generated_dir})
target_link_libraries(interop_fastdds_types PUBLIC fastrtps fastcdr)

add_executable(interop_fastdds_peer fastdds_peer.cpp)
target_link_libraries(interop_fastdds_peer PRIVATE interop_fastdds_types)
showme_target_defaults(interop_fastdds_peer)

showme_add_test(test_interop_fastdds
  SOURCES test_fastdds_interop.cpp
  DEPENDS showme::showme_analysis showme::showme_dds showme_test_support
  RUNS showme-analysis showme-planner interop_fastdds_peer
  DEFINITIONS SHOWME_FASTDDS_PROFILE="${CMAKE_CURRENT_SOURCE_DIR}/fastdds_loopback.xml"
  LABELS process dds
  TEST_PREFIX interop.)
# The bundled demonstration as the analysis service's test feeds it.
target_include_directories(test_interop_fastdds PRIVATE ${PROJECT_SOURCE_DIR}/tests/analysis)
