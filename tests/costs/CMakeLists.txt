# Costed arithmetic, the maths library's values and cycle costs, and the kernel SDK's integers
# and control flow.
add_executable(costs_tests costed_arithmetic_tests.cpp maths_library_tests.cpp maths_library_real32_tests.cpp maths_library_real64_tests.cpp kernel_sdk_tests.cpp
                           call_cost_tests.cpp memory_map_tests.cpp fpu_overlap_tests.cpp ieee_recommended_tests.cpp
                           ieee32_op_tests.cpp maths_library_tan_power_tests.cpp maths_library_dpower_tests.cpp real64_support_tests.cpp maths_library_dexp_tests.cpp
                           real64_op_tests.cpp maths_library_dtan_tests.cpp maths_library_datan_tests.cpp)
target_link_libraries(costs_tests PRIVATE t800emu_kernels catch_main)
catch_discover_tests(costs_tests)
