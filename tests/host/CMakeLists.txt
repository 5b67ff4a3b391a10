add_executable(host_tests frame_tests.cpp connection_tests.cpp conversation_tests.cpp)
target_link_libraries(host_tests PRIVATE t800emu_host Boost::headers catch_main)
catch_discover_tests(host_tests TEST_PREFIX "host: ")  # so that ctest -R host runs them all
