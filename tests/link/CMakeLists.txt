add_executable(link_tests fast_path_tests.cpp protocol_tests.cpp relay_tests.cpp throughput_tests.cpp)
target_link_libraries(link_tests PRIVATE t800emu_link catch_main)
catch_discover_tests(link_tests TEST_PREFIX "link: ")  # so that ctest -R link runs them all
