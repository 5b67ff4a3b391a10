# Tests of the emulator core: simulated time, the event kernel, the occam primitives (channels,
# ALT, PAR, timers) and the T800 scheduler (priorities, preemption, timeslicing, speed grades).
add_executable(core_tests
  helpers.cpp
  time_tests.cpp
  kernel_tests.cpp
  channel_tests.cpp
  alt_tests.cpp
  par_tests.cpp
  deadlock_tests.cpp
  scheduling_tests.cpp
  timer_tests.cpp
  frame_lifetime_tests.cpp
  instant_memory_tests.cpp
  error_kind_tests.cpp
  latency_distribution_tests.cpp)
target_link_libraries(core_tests PRIVATE t800emu_net catch_main)
# Named "core.<test case>" so that `ctest -R core` selects this suite.
catch_discover_tests(core_tests TEST_PREFIX "core.")
