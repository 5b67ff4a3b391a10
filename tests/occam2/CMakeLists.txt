# The occam 2 front end (docs/occam.md): per-construct parse and check tests (Catch2), the
# good programs that must check clean, and the bad-program corpus through `t800emu check`.
add_executable(occam2_tests lexer_tests.cpp parser_tests.cpp checker_tests.cpp)
target_link_libraries(occam2_tests PRIVATE t800emu_occam2 catch_main)
target_compile_definitions(occam2_tests PRIVATE OCCAM2_GOOD_DIR="${CMAKE_CURRENT_SOURCE_DIR}/good")
catch_discover_tests(occam2_tests TEST_PREFIX "occam2.")
# The shipped 2-DOF controller in occam against the C++ transliteration (torques, level times).
add_executable(occam2_controller_tests controller_tests.cpp)
target_link_libraries(occam2_controller_tests PRIVATE t800emu_occam2run catch_main)
target_compile_definitions(occam2_controller_tests PRIVATE OCCAM2_SHIPPED_DIR="${PROJECT_SOURCE_DIR}/occam_kernels/occam")
catch_discover_tests(occam2_controller_tests TEST_PREFIX "occam2.")
# Its pipeline and farm placed on their networks, against the single version.
add_executable(occam2_network_controller_tests network_controller_tests.cpp)
target_link_libraries(occam2_network_controller_tests PRIVATE t800emu_occam2run catch_main)
target_compile_definitions(occam2_network_controller_tests PRIVATE OCCAM2_SHIPPED_DIR="${PROJECT_SOURCE_DIR}/occam_kernels/occam")
catch_discover_tests(occam2_network_controller_tests TEST_PREFIX "occam2.")

set(EXPECT_CHECK sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.sh)
set(T800EMU_BIN $<TARGET_FILE:t800emu>)
set(BAD_DIR ${CMAKE_CURRENT_SOURCE_DIR}/bad)
set(OCCAM_BAD_TESTED "")

# occam_bad(NAME LINE COLUMN MESSAGE): `t800emu check bad/NAME.occ` exits 2, prints nothing on
# standard output and the one line "FILE:LINE:COLUMN: error: MESSAGE" on standard error.
function(occam_bad name line column message)
  add_test(NAME occam2.bad.${name}
           COMMAND ${EXPECT_CHECK} 2 "^${BAD_DIR}/${name}\\.occ:${line}:${column}: error: ${message}$"
                   ${T800EMU_BIN} check ${BAD_DIR}/${name}.occ)
  set(OCCAM_BAD_TESTED ${OCCAM_BAD_TESTED} ${name}.occ PARENT_SCOPE)
endfunction()
include(${CMAKE_CURRENT_SOURCE_DIR}/bad_cases.cmake)

file(GLOB bad_files RELATIVE ${BAD_DIR} ${BAD_DIR}/*.occ)
foreach(f IN LISTS bad_files)
  if(NOT f IN_LIST OCCAM_BAD_TESTED)
    message(FATAL_ERROR "tests/occam2/bad/${f} has no occam_bad() case (tests/occam2/make_bad.py)")
  endif()
endforeach()

# The good programs check clean: exit 0, nothing on either stream.
foreach(program commstime sieve sort_pump ring)
  add_test(NAME occam2.good.${program}
           COMMAND ${EXPECT_CHECK} 0 "" ${T800EMU_BIN} check ${CMAKE_CURRENT_SOURCE_DIR}/good/${program}.occ)
endforeach()

# The programs t800emu ships (occam_kernels/occam) check clean; the controller is the occam of
# the C++ transliteration (constants, declaration order, expressions: the script's docstring),
# and its sample file is what its generator writes. What they print is tests/occam2/run/.
set(SHIPPED_DIR ${PROJECT_SOURCE_DIR}/occam_kernels/occam)
foreach(program commstime sieve sort_pump ring controller_2dof controller_2dof_pipeline controller_2dof_farm)
  add_test(NAME occam2.shipped.${program}
           COMMAND ${EXPECT_CHECK} 0 "" ${T800EMU_BIN} check ${SHIPPED_DIR}/${program}.occ)
endforeach()
add_test(NAME occam2.shipped.controller_is_the_cpp COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check-controller-occam.py)
add_test(NAME occam2.shipped.controller_samples
         COMMAND sh -c "python3 \"$1\" | cmp - \"$2\"" sh ${PROJECT_SOURCE_DIR}/tools/make-controller-samples.py
                 ${SHIPPED_DIR}/controller_2dof.samples)
add_test(NAME occam2.shipped.controller_samples_table
         COMMAND sh -c "python3 \"$1\" --occam | cmp - \"$2\"" sh ${PROJECT_SOURCE_DIR}/tools/make-controller-samples.py
                 ${SHIPPED_DIR}/controller_2dof_samples.inc)

# The command line: a missing file, a folder, no file, two files.
add_test(NAME occam2.cli.missing_file
         COMMAND ${EXPECT_CHECK} 2 "^${BAD_DIR}/no_such\\.occ: error: cannot open file: No such file or directory$"
                 ${T800EMU_BIN} check ${BAD_DIR}/no_such.occ)
add_test(NAME occam2.cli.directory
         COMMAND ${EXPECT_CHECK} 2 "^${BAD_DIR}: error: cannot read file: Is a directory$" ${T800EMU_BIN} check ${BAD_DIR})
add_test(NAME occam2.cli.no_file
         COMMAND ${EXPECT_CHECK} 2 "^t800emu: error: check takes one occam file \\(t800emu check FILE\\.occ\\), got 0 arguments$"
                 ${T800EMU_BIN} check)
add_test(NAME occam2.cli.two_files
         COMMAND ${EXPECT_CHECK} 2 "^t800emu: error: check takes one occam file .*got 2 arguments$"
                 ${T800EMU_BIN} check ${BAD_DIR}/tab_indent.occ ${BAD_DIR}/tab_indent.occ)
# the driver itself fails on a wrong exit code, on output, and on an unmatched message
add_test(NAME occam2.cli.driver_rejects_other_code COMMAND ${EXPECT_CHECK} 0 "" sh -c "exit 2")
add_test(NAME occam2.cli.driver_rejects_stdout COMMAND ${EXPECT_CHECK} 0 "" sh -c "echo x")
add_test(NAME occam2.cli.driver_rejects_unmatched COMMAND ${EXPECT_CHECK} 2 "^right$" sh -c "echo wrong >&2; exit 2")
set_tests_properties(occam2.cli.driver_rejects_other_code occam2.cli.driver_rejects_stdout occam2.cli.driver_rejects_unmatched
                     PROPERTIES WILL_FAIL TRUE)

# Running occam (t800emu run FILE.occ, docs/occam.md "Running"): the shipped programs' output,
# computed independently (tests/occam2/run/README.md), and the failures a program can end in.
set(RUN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/run)
set(RUN_PROGRAM sh ${RUN_DIR}/run_program.sh ${T800EMU_BIN})
set(EXPECT_EXIT sh ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh)
foreach(program sieve sort_pump ring)
  add_test(NAME occam2.run.${program} COMMAND ${RUN_PROGRAM} ${SHIPPED_DIR}/${program}.occ ${RUN_DIR}/${program}.expected)
endforeach()
add_test(NAME occam2.run.commstime COMMAND ${RUN_PROGRAM} ${SHIPPED_DIR}/commstime.occ ${RUN_DIR}/commstime.regex)
add_test(NAME occam2.run.controller_2dof
         COMMAND ${RUN_PROGRAM} ${SHIPPED_DIR}/controller_2dof.occ ${RUN_DIR}/controller_2dof.regex
                 ${SHIPPED_DIR}/controller_2dof.samples --priority high)
# COMMSTIME's SEQ delta costs what the C++ transliteration's does (docs/examples/commstime, an
# independent path through the kernel SDK: 13.250 us an iteration at 20 MHz): within 1 %.
add_test(NAME occam2.run.commstime_as_cpp
         COMMAND sh -c "\"$0\" run \"$1\" --priority high </dev/null | awk '/SEQ delta/ { t = $4 / 10000; ok = t > 13.1175 && t < 13.3825 } END { exit ok ? 0 : 1 }'"
                 ${T800EMU_BIN} ${SHIPPED_DIR}/commstime.occ)
add_test(NAME occam2.run.deadlock
         COMMAND ${EXPECT_EXIT} 1 -e "^  deadlock\\.par@5.1. \\(PROC deadlock, .*deadlock\\.occ:10:7\\): input from channel b$"
                 -- ${T800EMU_BIN} run ${RUN_DIR}/deadlock.occ)
# the summary's per-process time: the sieve's 10 filters started at one place
add_test(NAME occam2.run.process_times
         COMMAND ${EXPECT_EXIT} 0 -e "^t800emu: CPU time of each process, by where it starts \\(% of the emulated time\\):$"
                 -e "^t800emu:   .*sieve\\.occ:94:7 +PROC filter +10 processes +[0-9]+\\.[0-9]{3} us +[0-9]+\\.[0-9]%$"
                 -- ${T800EMU_BIN} run ${SHIPPED_DIR}/sieve.occ)
add_test(NAME occam2.run.subscript
         COMMAND ${EXPECT_EXIT} 1 -e "^t800emu: .*subscript\\.occ:7:5: run-time error: subscript out of range$"
                 -- ${T800EMU_BIN} run ${RUN_DIR}/subscript.occ)
add_test(NAME occam2.run.stop
         COMMAND ${EXPECT_EXIT} 1 -e "^t800emu: .*stop\\.occ:5:5: run-time error: STOP$" -- ${T800EMU_BIN} run ${RUN_DIR}/stop.occ)
add_test(NAME occam2.run.overflow
         COMMAND ${EXPECT_EXIT} 1 -e "^t800emu: .*overflow\\.occ:7:5: run-time error: INT arithmetic overflow$"
                 -- ${T800EMU_BIN} run ${RUN_DIR}/overflow.occ)
add_test(NAME occam2.run.dpower
         COMMAND ${EXPECT_EXIT} 0 -o "^1024$"
                 -- ${T800EMU_BIN} run ${RUN_DIR}/dpower.occ)
add_test(NAME occam2.run.maths_timing
         COMMAND ${EXPECT_EXIT} 0 -o "^ATAN 0.5 [0-9]+$" -o "^ALOG 2.0 [0-9]+$"
                 -- ${T800EMU_BIN} run ${PROJECT_SOURCE_DIR}/docs/examples/occam/maths_timing.occ --priority high)
add_test(NAME occam2.run.wrong_entry
         COMMAND ${EXPECT_CHECK} 2 "^.*wrong_entry\\.occ:2:1: error: PROC main is the program's entry .*expected its parameters to be \\(CHAN OF BYTE keyboard, screen, error\\)$"
                 ${T800EMU_BIN} run ${RUN_DIR}/wrong_entry.occ)
add_test(NAME occam2.run.bad_option
         COMMAND ${EXPECT_CHECK} 2 "^t800emu: error: --priority 'middle': expected low or high$"
                 ${T800EMU_BIN} run ${SHIPPED_DIR}/sieve.occ --priority middle)

# occam programs configured onto networks (PROGRAM occam, docs/topology-format.md "occam
# programs"): the example runs on three T800s, and each way a configuration can be wrong is
# reported at its line.
set(CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/config)
add_test(NAME occam2.config.squares_on_three_nodes
         COMMAND ${EXPECT_EXIT} 0 -o "^    100$" -o "^link cpu.1..link2 -> cpu.2..link1 at 20 Mbit/s: 44 bytes"
                 -- ${T800EMU_BIN} run ${PROJECT_SOURCE_DIR}/docs/examples/occam/squares.top)
add_test(NAME occam2.config.line_screen_in_json
         COMMAND sh -c "\"$0\" run \"$1\" --format json | grep -q '\"screen\": \"123\"'" ${T800EMU_BIN} ${CONFIG_DIR}/line.top)
add_test(NAME occam2.config.one_node COMMAND ${EXPECT_EXIT} 0 -o "^    123$" -- ${T800EMU_BIN} run ${CONFIG_DIR}/one_node.top)
add_test(NAME occam2.config.unplaced
         COMMAND ${EXPECT_EXIT} 2 -e "unplaced\\.top:4:9: error: sink \\(the PAR's component at .*pipe\\.occ:25:5\\) is not PLACEd: PLACE sink ON <node>$"
                 -- ${T800EMU_BIN} run ${CONFIG_DIR}/unplaced.top)
add_test(NAME occam2.config.unknown
         COMMAND ${EXPECT_EXIT} 2 -e "unknown\\.top:10:1: error: the occam program has no component printer, expected one of source, relay, sink$"
                 -- ${T800EMU_BIN} run ${CONFIG_DIR}/unknown.top)
add_test(NAME occam2.config.no_link
         COMMAND ${EXPECT_EXIT} 2 -e "no_link\\.top:7:1: error: channel a from source to relay: no free link joins their nodes"
                 -- ${T800EMU_BIN} run ${CONFIG_DIR}/no_link.top)
add_test(NAME occam2.config.no_file
         COMMAND ${EXPECT_EXIT} 2 -e "no_file\\.top:2:9: error: PROGRAM occam needs PARAM file = NAME\\.occ"
                 -- ${T800EMU_BIN} run ${CONFIG_DIR}/no_file.top)
add_test(NAME occam2.config.not_a_configuration
         COMMAND ${EXPECT_EXIT} 2 -e "not_config\\.top:3:9: error: .*sequential\\.occ:3:3: error: expected a PAR here"
                 -- ${T800EMU_BIN} run ${CONFIG_DIR}/not_config.top)
add_test(NAME occam2.config.compile_error
         COMMAND ${EXPECT_EXIT} 2 -e "bad_occam\\.top:3:14: error: .*bad\\.occ:4:8: error: the value assigned is REAL32, expected INT"
                 -- ${T800EMU_BIN} run ${CONFIG_DIR}/bad_occam.top)
add_test(NAME occam2.config.deadlock_across_a_link
         COMMAND ${EXPECT_EXIT} 1 -e "^  left on cpu.0. \\(low priority\\), PROC left, .*deadlock\\.occ:5:5: waiting for input from channel a over link"
                 -- ${T800EMU_BIN} run ${CONFIG_DIR}/deadlock.top)
# Bad input never hangs: a loop with no way out meets the time bound, one inside a FUNCTION
# its cycle budget; data no T800 could hold is refused before the run.
add_test(NAME occam2.run.endless_loop
         COMMAND ${EXPECT_EXIT} 1 -e "stopped at the time bound of 0\\.5 s emulated" -e "^  loop \\(PROC loop, .*loop\\.occ:3:3\\): running"
                 -- ${T800EMU_BIN} run ${RUN_DIR}/loop.occ --max-time 0.5)
add_test(NAME occam2.run.endless_function
         COMMAND ${EXPECT_EXIT} 1 -e "floop\\.occ:7:7: run-time error: a FUNCTION ran more than 2\\^28 cycles without ending$"
                 -- ${T800EMU_BIN} run ${RUN_DIR}/floop.occ)
add_test(NAME occam2.run.too_big
         COMMAND ${EXPECT_CHECK} 2 "^.*big\\.occ:3:18: error: the names declared here and before it in this workspace take more than 64 MiB, expected a program whose data fits a T800's memory$"
                 ${T800EMU_BIN} run ${RUN_DIR}/big.occ)
set_tests_properties(occam2.run.endless_function PROPERTIES TIMEOUT 300)
