# The IDL of every topic, compiled to C by idlc (never committed) and built into one library.
set(SHOWME_IDL_FILES
  showme_common.idl
  showme_rpc.idl
  showme_perception.idl
  showme_scene_graph.idl
  showme_segmentation.idl
  showme_task_plan.idl
  showme_control.idl
  showme_planning.idl
  showme_execution.idl
  showme_bench.idl)

idlc_generate(TARGET showme_idl_generated
  FILES ${SHOWME_IDL_FILES}
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}
  DEFAULT_EXTENSIBILITY final
  WARNINGS no-implicit-extensibility)

add_library(showme_idl STATIC)
add_library(showme::showme_idl ALIAS showme_idl)
target_link_libraries(showme_idl PRIVATE $<BUILD_INTERFACE:showme_idl_generated> PUBLIC CycloneDDS::ddsc)
target_include_directories(showme_idl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/showme/idl>)
install(TARGETS showme_idl EXPORT showmeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(_idl ${SHOWME_IDL_FILES})
  get_filename_component(_name ${_idl} NAME_WE)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${_name}.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/showme/idl)
endforeach()
