add_executable(link_tests main.cpp fast_path_tests.cpp protocol_tests.cpp relay_tests.cpp throughput_tests.cpp)
target_link_libraries(link_tests PRIVATE t800emu_link Catch2::Catch2)
catch_discover_tests(link_tests TEST_PREFIX "link: ")  # so that ctest -R link runs them all
