# Support shared by the tests: child processes owned by a test, loopback DDS configuration.
add_library(showme_test_support STATIC child_process.cpp temporary_directory.cpp)
target_include_directories(showme_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(showme_test_support PUBLIC showme::showme_core showme::showme_dataset)
target_compile_definitions(showme_test_support PRIVATE SHOWME_LOOPBACK_CONFIG="${SHOWME_LOOPBACK_CONFIG}")
showme_target_defaults(showme_test_support)
