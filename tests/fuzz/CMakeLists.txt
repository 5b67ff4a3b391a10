# libFuzzer harnesses, built with clang by the fuzz preset (T800EMU_FUZZ=ON); the top-level
# CMakeLists.txt adds -fsanitize=fuzzer-no-link,address,undefined to every library so the
# fuzzer sees their coverage. Seed corpus: topologies/*.top; dictionary: topology.dict.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "T800EMU_FUZZ needs clang (cmake --preset fuzz)")
endif()

add_executable(topology_fuzz topology_fuzz.cpp)
target_link_libraries(topology_fuzz PRIVATE t800emu_net_topology)
target_link_options(topology_fuzz PRIVATE -fsanitize=fuzzer)

# parse + one emulated period (slower; reaches the network builder and the programs)
add_executable(run_fuzz run_fuzz.cpp)
target_link_libraries(run_fuzz PRIVATE t800emu_app)
target_link_options(run_fuzz PRIVATE -fsanitize=fuzzer)

# the host link's frame decoder (docs/host-protocol.md)
add_executable(host_frame_fuzz host_frame_fuzz.cpp)
target_link_libraries(host_frame_fuzz PRIVATE t800emu_host)
target_link_options(host_frame_fuzz PRIVATE -fsanitize=fuzzer)

# the occam 2 front end: lex, parse and check (seeds: tests/occam2/good and tests/occam2/bad)
add_executable(occam2_fuzz occam2_fuzz.cpp)
target_link_libraries(occam2_fuzz PRIVATE t800emu_occam2)
target_link_options(occam2_fuzz PRIVATE -fsanitize=fuzzer)
