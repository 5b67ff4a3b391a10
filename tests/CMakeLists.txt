find_package(Catch2 REQUIRED)
include(${Catch2_DIR}/Catch.cmake)
add_subdirectory(topology)
