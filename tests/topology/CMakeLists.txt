find_package(Catch2 REQUIRED)
include(${Catch2_DIR}/Catch.cmake)

add_executable(topology_tests topology_tests.cpp)
target_link_libraries(topology_tests PRIVATE t800emu_net_topology catch_main)
catch_discover_tests(topology_tests)
