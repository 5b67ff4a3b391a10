# Networks (issue 3): every mapping computes the single CPU's torques, the farm's protocol
# moves the bytes its layout says, farm topologies that cannot be built are refused, the
# classic deadlocks are reported, and `t800emu compare` works from the command line.
add_executable(networks_tests main.cpp mapping_tests.cpp farm_tests.cpp deadlock_tests.cpp compare_tests.cpp graph_tests.cpp
                              error_kind_tests.cpp probe_tests.cpp switch_differential_tests.cpp
                              report_text_tests.cpp)
target_link_libraries(networks_tests PRIVATE t800emu_app Catch2::Catch2)
target_compile_definitions(networks_tests PRIVATE T800EMU_TOPOLOGY_DIR="${PROJECT_SOURCE_DIR}/topologies"
                                                  T800EMU_BAD_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad")
catch_discover_tests(networks_tests)

# The command line, with exit codes (tests/cli/expect_exit.sh).
set(EXPECT_EXIT sh ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh)
set(BIN $<TARGET_FILE:t800emu>)
set(TOP ${PROJECT_SOURCE_DIR}/topologies)
function(network_cli_test name code)
  add_test(NAME networks.cli.${name} COMMAND ${EXPECT_EXIT} ${code} ${ARGN})
endfunction()
network_cli_test(compare_table 0 -o "^single\\.top +single +1 " -o "^farm7\\.top +farm +8 " -o "^conclusion: .*fastest is single\\.top"
                 -- ${BIN} compare ${TOP}/single.top ${TOP}/pipeline4.top ${TOP}/farm3.top ${TOP}/farm7.top --periods 20)
network_cli_test(compare_one_file 2 -e "compare takes two or more topology files, got 1" -- ${BIN} compare ${TOP}/single.top)
network_cli_test(compare_bad_file 2 -e "worker_gap\\.top:[0-9]+:[0-9]+: .*worker\\[1\\]"
                 -- ${BIN} compare ${TOP}/single.top ${CMAKE_CURRENT_SOURCE_DIR}/bad/worker_gap.top)
# The pipeline's stages only send forward: the backward directions carry the acknowledges.
network_cli_test(run_pipeline_acks_only 0
                 -o "^link level\\[0\\]\\.link2 -> level\\[1\\]\\.link1 at 20 Mbit/s: [1-9][0-9]* bytes, busy [0-9.]+%$"
                 -o "^link level\\[1\\]\\.link1 -> level\\[0\\]\\.link2 at 20 Mbit/s: 0 bytes, busy [0-9.]+% \\(acknowledges only, of the bytes sent the other way\\)$"
                 -- ${BIN} run ${TOP}/pipeline4.top --periods 5)
# (";" would split the CMake argument: "." stands for it)
network_cli_test(compare_tie 0 -o "^conclusion: none meets its deadline. fastest is a tie between farm7\\.top and farm64\\.top "
                 -- ${BIN} compare ${TOP}/farm7.top ${TOP}/farm64.top --periods 3)
network_cli_test(run_farm 0 -o "program farm" -o "^link master\\.link2 -> worker\\[0\\]\\.link1 at 20 Mbit/s" -o "^communication "
                 -- ${BIN} run ${TOP}/farm3.top --periods 5)
# Farm topologies that do not fit the program: exit 2 with the file, line and column.
foreach(bad worker_gap worker_on_master unreachable_worker worker_twice no_master unknown_process two_on_node)
  network_cli_test(bad_${bad} 2 -e "${bad}\\.top:[0-9]+:[0-9]+: " -- ${BIN} run ${CMAKE_CURRENT_SOURCE_DIR}/bad/${bad}.top)
endforeach()
# The precedence graph from the command line: JSON with the paper's four levels, and DOT that
# Graphviz renders (tools/install-deps.sh installs graphviz).
network_cli_test(graph_json 0 -o "\"kernel\": \"paper-2dof\"" -o "\"critical_path_cycles\": [1-9]" -o "\"level\": 4,"
                 -- ${BIN} graph ${TOP}/single.top --format json)
network_cli_test(graph_text 0 -o "^level 4: 2 operations" -o "^critical path: " -- ${BIN} graph)
network_cli_test(graph_two_files 2 -e "graph takes one topology file, got 2" -- ${BIN} graph ${TOP}/single.top ${TOP}/farm3.top)
find_program(DOT_PROGRAM dot REQUIRED)
add_test(NAME networks.cli.graph_dot_renders
         COMMAND sh -c "\"$1\" graph \"$2\" --format dot | \"$3\" -Tsvg | grep -q '<svg'" sh ${BIN} ${TOP}/farm7.top ${DOT_PROGRAM})
network_cli_test(kernels_lists 0 -o "^  paper-2dof: " -o "^    precision +REAL32 \\| REAL64" -o "^  farm: " -- ${BIN} kernels)
network_cli_test(param_option 0 -o "program single \\(REAL64, trig once" -- ${BIN} --param precision=REAL64 --periods 2)
network_cli_test(param_unknown 2 -e "^t800emu: error: unknown parameter 'nosuch'$" -- ${BIN} --param nosuch=1 --periods 2)
network_cli_test(param_out_of_range 2 -e "^t800emu: error: --param M=-5 is out of range \\(expected 0 .. 1000000\\)$" -- ${BIN} --param M=-5)
network_cli_test(param_not_pair 2 -e "--param 'm1' is not NAME=VALUE" -- ${BIN} --param m1)
