# Running occam 2 (docs/occam.md, "Running"; docs/cost-model.md, "occam 2 programs"): one test
# per construct, its value computed by hand and its cycles summed by hand from the instruction
# sequence the cost model says the compiler emits, measured as the difference between two
# programs that differ only in that construct.
add_executable(occam2run_tests program_run.cpp integer_tests.cpp control_tests.cpp array_tests.cpp routine_tests.cpp ieee_function_tests.cpp
                               real_tests.cpp concurrency_tests.cpp run_time_error_tests.cpp process_time_tests.cpp
                               code_size_tests.cpp intrinsic_tests.cpp tan_atan2_power_tests.cpp real64_op_routine_tests.cpp)
target_include_directories(occam2run_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(occam2run_tests PRIVATE t800emu_occam2run catch_main)
catch_discover_tests(occam2run_tests TEST_PREFIX "occam2run: ")
