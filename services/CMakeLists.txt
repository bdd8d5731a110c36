find_package(Threads REQUIRED)
add_subdirectory(core)
add_subdirectory(common)
add_subdirectory(showme)
