# Networks (issue 3): every mapping computes the single CPU's torques, the farm's protocol
# moves the bytes its layout says, farm topologies that cannot be built are refused, the
# classic deadlocks are reported, and `t800emu compare` works from the command line.
add_executable(networks_tests mapping_tests.cpp farm_tests.cpp deadlock_tests.cpp compare_tests.cpp graph_tests.cpp
                              error_kind_tests.cpp probe_tests.cpp switch_differential_tests.cpp trace_tests.cpp
                              report_text_tests.cpp pipeline_stage_tests.cpp host_link_tests.cpp)
target_link_libraries(networks_tests PRIVATE t800emu_app catch_main)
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
# Traces (docs/traces.md): --trace and --vcd write their files whole, the same bytes twice,
# compare one per topology; the options' errors exit 2 and name the reason.
set(TRACE_DIR ${CMAKE_CURRENT_BINARY_DIR}/trace_out)
add_test(NAME networks.cli.trace_run_writes_both
         COMMAND sh -c "rm -rf \"$3\" && mkdir -p \"$3\" && \"$1\" run \"$2\" --periods 3 --trace \"$3/t.json\" --vcd \"$3/t.vcd\" >/dev/null \
&& head -c 15 \"$3/t.json\" | grep -q '{\"traceEvents\"' && grep -q '^\\$timescale 1ps \\$end' \"$3/t.vcd\" \
&& ! ls \"$3\" | grep -q tmp" sh ${BIN} ${TOP}/pipeline4.top ${TRACE_DIR}/run)
add_test(NAME networks.cli.trace_same_bytes_twice
         COMMAND sh -c "rm -rf \"$3\" && mkdir -p \"$3\" && for i in 1 2; do \"$1\" run \"$2\" --periods 4 --trace-periods 2:2 \
--trace \"$3/t$i.json\" --vcd \"$3/t$i.vcd\" >/dev/null || exit 1; done && cmp \"$3/t1.json\" \"$3/t2.json\" && cmp \"$3/t1.vcd\" \"$3/t2.vcd\"" sh
         ${BIN} ${TOP}/farm3.top ${TRACE_DIR}/twice)
add_test(NAME networks.cli.trace_compare_one_per_topology
         COMMAND sh -c "rm -rf \"$4\" && mkdir -p \"$4\" && \"$1\" compare \"$2\" \"$3\" --periods 2 --trace \"$4/c.json\" >/dev/null \
&& test -s \"$4/c-single.json\" && test -s \"$4/c-pipeline4.json\" && ! test -e \"$4/c.json\"" sh
         ${BIN} ${TOP}/single.top ${TOP}/pipeline4.top ${TRACE_DIR}/compare)
network_cli_test(trace_missing_folder 2 -e "^t800emu: error: cannot write /nonexistent-t800emu/t\\.json: folder /nonexistent-t800emu does not exist$"
                 -- ${BIN} --periods 2 --trace /nonexistent-t800emu/t.json)
network_cli_test(vcd_missing_folder 2 -e "cannot write /nonexistent-t800emu/t\\.vcd: folder /nonexistent-t800emu does not exist"
                 -- ${BIN} --periods 2 --vcd /nonexistent-t800emu/t.vcd)
network_cli_test(trace_periods_not_pair 2 -e "--trace-periods '5' is not FIRST:COUNT" -- ${BIN} --trace-periods 5 --trace t.json)
network_cli_test(trace_periods_zero 2 -e "--trace-periods 0:3 is out of range \\(expected FIRST 1 \\.\\. 100000000, COUNT 1 \\.\\. 100000\\)"
                 -- ${BIN} --trace-periods 0:3 --trace t.json)
network_cli_test(trace_periods_alone 2 -e "--trace-periods needs --trace, --vcd, --svg or --html" -- ${BIN} --trace-periods 1:2)
network_cli_test(trace_not_for_costs 2 -e "apply to run and compare, not costs" -- ${BIN} costs --trace t.json)
network_cli_test(trace_not_for_graph 2 -e "apply to run and compare, not graph" -- ${BIN} graph --vcd t.vcd)
network_cli_test(trace_compare_same_stem 2 -e "two topologies named single would write the same trace"
                 -- ${BIN} compare ${TOP}/single.top ${TOP}/single.top --trace t.json)
network_cli_test(trace_help 0 -o "--trace-periods arg" -o "--vcd arg" -- ${BIN} --help)
