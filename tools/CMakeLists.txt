# The embedded default case study is topologies/single.top, compiled in.
file(READ ${PROJECT_SOURCE_DIR}/topologies/single.top T800EMU_SINGLE_TOP)
configure_file(app/default_topology.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_topology.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/topologies/single.top)

# The command line's own pieces: the embedded default topology, files written whole, the
# per-period CSV and the progress line.
add_library(t800emu_app STATIC ${CMAKE_CURRENT_BINARY_DIR}/default_topology.cpp app/atomic_file.cpp app/period_csv.cpp
                               app/progress.cpp app/pictures.cpp
                               app/number_text.cpp app/eval_command.cpp app/call_command.cpp
                               app/plan_command.cpp app/plan_output.cpp app/case_pool.cpp app/mpi_world.cpp
                               app/host_plant.cpp app/serve_command.cpp app/check_command.cpp
                               app/occam_run_command.cpp)
target_link_libraries(t800emu_app PUBLIC t800emu_kernels t800emu_session t800emu_trace t800emu_picture t800emu_plan t800emu_host t800emu_occam2 t800emu_occam2run)
# `mpirun -n N t800emu plan` splits a sweep across ranks (docs/planning.md); without MPI the
# build works and refuses such a launch.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(t800emu_app PRIVATE MPI::MPI_CXX)
  target_compile_definitions(t800emu_app PRIVATE T800EMU_HAVE_MPI)
endif()
find_package(Threads REQUIRED)
target_link_libraries(t800emu_app PUBLIC Threads::Threads)

add_executable(t800emu t800emu.cpp)
target_link_libraries(t800emu PRIVATE t800emu_app Boost::program_options)

# Benchmarks are run on purpose, not as tests: cmake --build build/release --target t800emu-bench
# The suite also runs COMMSTIME, the same source as the docs/examples/commstime user program.
add_executable(t800emu-bench EXCLUDE_FROM_ALL bench.cpp ${PROJECT_SOURCE_DIR}/docs/examples/commstime/commstime.cpp)
target_link_libraries(t800emu-bench PRIVATE t800emu_app)
target_compile_definitions(t800emu-bench PRIVATE T800EMU_TOPOLOGIES_DIR="${PROJECT_SOURCE_DIR}/topologies")
