# The controller's torques against Orocos KDL (a test-only oracle), and the level timing
# regression test of the paper's case study.
find_package(orocos_kdl REQUIRED)

add_executable(kernels_tests torque_tests.cpp level_timing_tests.cpp newton_euler_tests.cpp)
target_include_directories(kernels_tests SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(kernels_tests PRIVATE t800emu_app ${orocos_kdl_LIBRARIES} catch_main)
target_compile_definitions(kernels_tests PRIVATE T800EMU_TOPOLOGY_DIR="${PROJECT_SOURCE_DIR}/topologies")
catch_discover_tests(kernels_tests)
