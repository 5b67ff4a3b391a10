# The command line, run as a user runs it. Exit codes are checked by expect_exit.sh (a plain
# add_test with PASS_REGULAR_EXPRESSION would ignore them); the JSON report and --output are
# checked by cli_tests, which runs the binary and parses its output with nlohmann::json.
set(EXPECT_EXIT sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
set(T800EMU_BIN $<TARGET_FILE:t800emu>)
set(SINGLE_TOP ${PROJECT_SOURCE_DIR}/topologies/single.top)

function(cli_test name code)
  add_test(NAME cli.${name} COMMAND ${EXPECT_EXIT} ${code} ${ARGN})
endfunction()

# success
cli_test(no_arguments 0 -o "^level +timer 0" -o "^1 +[0-9.]+ us" -- ${T800EMU_BIN})
cli_test(help 0 -o "usage: t800emu" -o "--format" -- ${T800EMU_BIN} --help)
cli_test(help_short 0 -o "usage: t800emu" -- ${T800EMU_BIN} -h)
cli_test(version 0 -o "^t800emu ${PROJECT_VERSION}$" -- ${T800EMU_BIN} --version)
cli_test(costs 0 -o "^fpldnlsn +[0-9]+ +[0-9]+ " -o "^lend \\(loops\\) +11 +2 " -o "ClockIn" -- ${T800EMU_BIN} costs)
cli_test(run_file 0 -o "topology .*single\\.top" -o "^total " -- ${T800EMU_BIN} run ${SINGLE_TOP} --periods 10)
cli_test(run_file_without_command 0 -o "^4 +[0-9.]+ us" -- ${T800EMU_BIN} ${SINGLE_TOP} --periods 10)
cli_test(real64 0 -o "REAL64" -- ${T800EMU_BIN} --periods 10 --precision REAL64)
cli_test(format_json 0 -o "\"levels\"" -- ${T800EMU_BIN} --periods 10 --format json)
cli_test(costs_json 0 -o "^  \"instructions\": .$" -o "^  \"facts\": .$" -- ${T800EMU_BIN} costs --format json)

# usage and input errors: exit 2, a message on standard error
cli_test(unknown_option 2 -e "unrecognised option '--no-such-option'" -- ${T800EMU_BIN} --no-such-option)
cli_test(format_bogus 2 -e "--format 'bogus' is not known" -- ${T800EMU_BIN} --format bogus)
cli_test(missing_file 2 -e "no_such_topology\\.top" -e "cannot open" --
         ${T800EMU_BIN} run ${CMAKE_CURRENT_BINARY_DIR}/no_such_topology.top)
cli_test(precision_real16 2 -e "^t800emu: error: precision 'REAL16' is not known \\(expected REAL32 or REAL64\\)$" -n --
         ${T800EMU_BIN} --precision REAL16)
cli_test(periods_0 2 -e "--periods 0 is out of range" -- ${T800EMU_BIN} --periods 0)
cli_test(periods_not_a_number 2 -e "periods" -- ${T800EMU_BIN} --periods ten)
cli_test(trig_bogus 2 -e "trig 'sometimes' is not known" -- ${T800EMU_BIN} --trig sometimes)
cli_test(parameters_bogus 2 -e "parameters 'consts' is not known" -- ${T800EMU_BIN} --parameters consts)
cli_test(max_time_0 2 -e "--max-time" -- ${T800EMU_BIN} --max-time 0)
cli_test(costs_with_argument 2 -e "costs takes no arguments" -- ${T800EMU_BIN} costs ${SINGLE_TOP})
# costs and kernels print tables no emulation option changes: such an option is refused, not ignored
cli_test(costs_refuses_periods 2 -e "^t800emu: error: --periods is not an option of costs \\(it takes --format, --output, --call and --arg\\)$" -n --
         ${T800EMU_BIN} costs --periods 5)
cli_test(costs_refuses_param 2 -e "^t800emu: error: --param is not an option of costs " -n -- ${T800EMU_BIN} costs --param M=1)
cli_test(costs_refuses_csv 2 -e "^t800emu: error: --csv is an option of run, not of costs$" -n -- ${T800EMU_BIN} costs --csv x.csv)
# costs --call NAME --arg X: one library call's cycles (the values: tests/costs/call_cost_tests.cpp)
cli_test(costs_call_dsin 0 -o "^DSIN \\(0\\.85\\) REAL64: [0-9]+ cycles = [0-9.]+ us at 20 MHz, result 0\\.7512" --
         ${T800EMU_BIN} costs --call DSIN --arg 0.85)
cli_test(costs_call_json 0 -o "^\\{\"call\":\"COS\",\"arg\":-7\\.5,\"cycles\":[0-9]+,\"precision\":\"REAL32\"\\}$" --
         ${T800EMU_BIN} costs --call COS --arg -7.5 --format json)
cli_test(costs_call_unknown 2 -e "^t800emu: error: --call 'FLOATING.UNPACK' is not a costed library routine \\(expected SIN, COS, ATAN, .*, DSIN, DCOS, .* or .+\\)$" -n --
         ${T800EMU_BIN} costs --call FLOATING.UNPACK --arg 1)
cli_test(costs_call_one_of_two 2 -e "^t800emu: error: --arg '1,2' is not a number$" -n -- ${T800EMU_BIN} costs --call SIN --arg 1,2)
cli_test(costs_call_not_a_number 2 -e "^t800emu: error: --arg '0\\.8x' is not a number$" -n -- ${T800EMU_BIN} costs --call SIN --arg 0.8x)
cli_test(costs_call_two_numbers 2 -e "^t800emu: error: --arg '1 2' is not a number$" -n -- ${T800EMU_BIN} costs --call SIN --arg "1 2")
cli_test(costs_call_infinite 2 -e "^t800emu: error: --arg 'inf' is not a finite number$" -n -- ${T800EMU_BIN} costs --call DSIN --arg inf)
cli_test(costs_call_nan 2 -e "^t800emu: error: --arg 'nan' is not a finite number$" -n -- ${T800EMU_BIN} costs --call DCOS --arg nan)
cli_test(costs_call_overflow 2 -e "^t800emu: error: --arg '1e999' is not a finite number$" -n -- ${T800EMU_BIN} costs --call DCOS --arg 1e999)
cli_test(costs_arg_without_call 2 -e "^t800emu: error: --arg needs --call \\(costs --call NAME --arg X\\)$" -n --
         ${T800EMU_BIN} costs --arg 0.5)
cli_test(costs_call_without_arg 2 -e "^t800emu: error: --call needs --arg \\(costs --call NAME --arg X\\)$" -n --
         ${T800EMU_BIN} costs --call SIN)
cli_test(run_refuses_call 2 -e "^t800emu: error: --call is an option of costs, not of run$" -n -- ${T800EMU_BIN} --call SIN --arg 1)
cli_test(kernels_refuses_arg 2 -e "^t800emu: error: --arg is an option of costs, not of kernels$" -n -- ${T800EMU_BIN} kernels --arg 1)
cli_test(kernels_refuses_precision 2 -e "^t800emu: error: --precision is not an option of kernels " -n --
         ${T800EMU_BIN} kernels --precision REAL64)
# -o is checked before any work: into a missing folder, the run that would end on its time bound
# (exit 1) is never started
cli_test(output_missing_folder_before_run 2 -e "^t800emu: error: cannot write .*/no_such_folder/r\\.txt: no folder .*/no_such_folder$"
         -- ${T800EMU_BIN} --max-time 0.0005 -o ${CMAKE_CURRENT_BINARY_DIR}/no_such_folder/r.txt)
cli_test(two_topologies 2 -e "one topology file, got 2" -- ${T800EMU_BIN} run ${SINGLE_TOP} ${SINGLE_TOP})

# --csv and --brief (the CSV's contents: cli_tests)
cli_test(csv_missing_folder 2 -e "cannot write .*/no_such_folder/p\\.csv: no folder .*/no_such_folder$" -n --
         ${T800EMU_BIN} --periods 5 --csv ${CMAKE_CURRENT_BINARY_DIR}/no_such_folder/p.csv)
cli_test(brief 0 -o "^processors: 1, busiest cpu busy" -- ${T800EMU_BIN} --periods 5 --brief)
# The progress line, on a terminal only: `script` gives the run one (util-linux). A pipe or a file
# sees none (cli_tests).
find_program(SCRIPT_COMMAND script)
if(SCRIPT_COMMAND)
  # The line first shows after a second: enough periods to run for several (a sanitized build
  # runs about 50 times slower).
  if(T800EMU_SANITIZE)
    set(progress_periods 1500)
  else()
    set(progress_periods 15000)
  endif()
  cli_test(progress_on_a_terminal 0 -o "t800emu: [0-9]+/${progress_periods} periods \\([0-9]+%\\), [0-9]+ periods/s, [0-9]+ s left"
           -- ${SCRIPT_COMMAND} -qec "${T800EMU_BIN} run ${PROJECT_SOURCE_DIR}/topologies/farm7.top --periods ${progress_periods} --brief" /dev/null)
endif()

# emulation errors: exit 1 (the time bound ends a 1000-period run after 0.5 ms emulated)
cli_test(time_bound 1 -e "time bound" -- ${T800EMU_BIN} --max-time 0.0005)

# the driver itself: each of these must fail, so the checks above are real
add_test(NAME cli.driver_rejects_other_exit_code COMMAND ${EXPECT_EXIT} 0 -- sh -c "exit 2")
add_test(NAME cli.driver_rejects_success_when_failure_expected COMMAND ${EXPECT_EXIT} 2 -- sh -c "exit 0")
add_test(NAME cli.driver_rejects_unmatched_stdout COMMAND ${EXPECT_EXIT} 0 -o "level" -- sh -c "echo costs")
add_test(NAME cli.driver_rejects_unmatched_stderr COMMAND ${EXPECT_EXIT} 0 -e "level" -- sh -c "echo level")
# -n (nothing written): output on stdout, or a file left at the --output path, is a failure
add_test(NAME cli.driver_rejects_stdout_when_nothing_expected COMMAND ${EXPECT_EXIT} 2 -n -- sh -c "echo report; exit 2")
add_test(NAME cli.driver_rejects_output_file_left
         COMMAND ${EXPECT_EXIT} 2 -n -- sh -c "for a; do last=$a; done; [ -n \"$last\" ] && : >\"$last\"; exit 2" sh)
add_test(NAME cli.driver_rejects_other_exit_code_with_output COMMAND ${EXPECT_EXIT} 2 -n -- sh -c "[ $# -eq 0 ] && exit 2; exit 0" sh)
set_tests_properties(cli.driver_rejects_other_exit_code cli.driver_rejects_success_when_failure_expected
                     cli.driver_rejects_unmatched_stdout cli.driver_rejects_unmatched_stderr
                     cli.driver_rejects_stdout_when_nothing_expected cli.driver_rejects_output_file_left
                     cli.driver_rejects_other_exit_code_with_output
                     PROPERTIES WILL_FAIL TRUE)
# and it accepts a command that fails the same way twice and writes nothing
add_test(NAME cli.driver_accepts_nothing_written COMMAND ${EXPECT_EXIT} 2 -n -e "^bad$" -- sh -c "echo bad >&2; exit 2")

# JSON report and --output
add_executable(cli_tests cli_tests.cpp)
target_link_libraries(cli_tests PRIVATE t800emu_options nlohmann_json::nlohmann_json catch_main)
target_compile_definitions(cli_tests PRIVATE T800EMU_BINARY="$<TARGET_FILE:t800emu>"
                                             T800EMU_TOPOLOGY_DIR="${PROJECT_SOURCE_DIR}/topologies")
add_dependencies(cli_tests t800emu)
catch_discover_tests(cli_tests)

# eval: one inverse-dynamics kernel at one state (the values themselves: tests/kernels).
cli_test(eval_json 0 -o "^  \"tau\": .$" -o "^  \"cycles\": [1-9][0-9]*,$" -o "^  \"us\": [0-9.]+,$"
         -- ${T800EMU_BIN} eval --robot puma560 --q 0,0.785,3.14,0,0.785,0 --qd 0.1,0.2,0.3,0.4,0.5,0.6 --qdd 1,1,1,1,1,1 --format json)
cli_test(eval_text 0 -o "^robot paper, kernel closed-form, REAL64$" -o "^tau1 = [-0-9.e]+, tau2 = [-0-9.e]+ N m$" -o "^[0-9]+ cycles, [0-9.]+ us on a T800-20$"
         -- ${T800EMU_BIN} eval --robot paper --kernel closed-form --q 0.3,0.6 --qd 0.1,0.2 --qdd 1,2 --precision REAL64)
foreach(robot twolink cicese slotine-li)
  cli_test(eval_${robot} 0 -o "^robot ${robot}, kernel newton-euler, REAL32$" -- ${T800EMU_BIN} eval --robot ${robot} --q 0.3,0.6 --qd 0.1,0.2 --qdd 1,2)
endforeach()
cli_test(eval_unknown_robot 2 -e "^t800emu: error: robot 'puma' is not known \\(expected paper, twolink, cicese, slotine-li, puma560\\)$" -n
         -- ${T800EMU_BIN} eval --robot puma --q 1 --qd 1 --qdd 1)
cli_test(eval_unknown_kernel 2 -e "^t800emu: error: kernel 'lagrange' is not known \\(expected closed-form or newton-euler\\)$" -n
         -- ${T800EMU_BIN} eval --kernel lagrange --q 1,1 --qd 1,1 --qdd 1,1)
cli_test(eval_wrong_length 2 -e "^t800emu: error: --qd has 5 values. robot puma560 has 6 joints$" -n
         -- ${T800EMU_BIN} eval --robot puma560 --q 1,1,1,1,1,1 --qd 1,1,1,1,1 --qdd 1,1,1,1,1,1)
cli_test(eval_not_numbers 2 -e "^t800emu: error: --q '1,x' is not a list of numbers \\(say --q 0.1,0.2\\)$" -n
         -- ${T800EMU_BIN} eval --q 1,x --qd 1,1 --qdd 1,1)
cli_test(eval_out_of_range 2 -e "^t800emu: error: --qdd value 2 \\(10000000\\) is out of range \\(expected -1000000 .. 1000000 rad/s\\^2\\)$" -n
         -- ${T800EMU_BIN} eval --q 1,1 --qd 1,1 --qdd 1,1e7)
cli_test(eval_closed_form_planar 0 -o "^robot cicese, kernel closed-form, REAL32$" -- ${T800EMU_BIN} eval --robot cicese --kernel closed-form --q 1,1 --qd 1,1 --qdd 1,1)
cli_test(eval_closed_form_not_planar 2 -e "^t800emu: error: kernel closed-form is for the planar 2-DOF arms \\(paper, twolink, cicese, slotine-li\\). use newton-euler for puma560$" -n
         -- ${T800EMU_BIN} eval --robot puma560 --kernel closed-form --q 1,1,1,1,1,1 --qd 1,1,1,1,1,1 --qdd 1,1,1,1,1,1)
cli_test(run_closed_form_not_planar 2 -e "^t800emu: error: PARAM kernel = closed-form is for the planar 2-DOF arms \\(paper, twolink, cicese, slotine-li\\), not robot puma560: use newton-euler$" -n
         -- ${T800EMU_BIN} run ${PROJECT_SOURCE_DIR}/topologies/puma560-single.top --param kernel=closed-form --periods 2)
cli_test(eval_missing_state 2 -e "^t800emu: error: eval needs --qdd \\(the joint accelerations, comma-separated\\)$" -n
         -- ${T800EMU_BIN} eval --q 1,1 --qd 1,1)
cli_test(eval_refuses_periods 2 -e "^t800emu: error: --periods is not an option of eval " -n -- ${T800EMU_BIN} eval --periods 3 --q 1,1 --qd 1,1 --qdd 1,1)
cli_test(eval_options_only_for_eval 2 -e "^t800emu: error: --robot is an option of eval, not of run$" -n -- ${T800EMU_BIN} run --robot puma560)
cli_test(eval_takes_no_file 2 -e "^t800emu: error: eval takes no topology file" -n -- ${T800EMU_BIN} eval ${SINGLE_TOP} --q 1,1 --qd 1,1 --qdd 1,1)
