# The planning level: the sweep model (plan_tests) and `t800emu plan` as a user runs it: the same
# bytes whatever the threads or ranks, failed cases as rows, an interrupted sweep's CSV, and bad
# sweep files (bad/: exit 2, file:line:column, nothing written).
add_executable(plan_tests plan_tests.cpp)
target_link_libraries(plan_tests PRIVATE t800emu_plan t800emu_kernels catch_main)
target_compile_definitions(plan_tests PRIVATE T800EMU_PLAN_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/docs/examples/planning")
catch_discover_tests(plan_tests TEST_PREFIX "plan.")

set(BIN $<TARGET_FILE:t800emu>)
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(EXPECT_EXIT sh ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh)

add_test(NAME plan.same_bytes_on_1_and_2_threads
         COMMAND sh ${HERE}/same_output.sh -- ${BIN} plan ${HERE}/small.toml --jobs 1 -- ${BIN} plan ${HERE}/small.toml --jobs 2)
add_test(NAME plan.interrupted_sweep_keeps_whole_rows COMMAND sh ${HERE}/interrupt.sh ${BIN} ${HERE}/long.toml)
add_test(NAME plan.failed_case_is_a_row
         COMMAND ${EXPECT_EXIT} 0 -o "^sweep .*failing\\.toml: 2 cases, 1 failed$"
                 -o "^2 +0 +- +0\\.0005 .*stopped at the time bound of 0\\.000500 s emulated" -- ${BIN} plan ${HERE}/failing.toml)
add_test(NAME plan.example_sweep COMMAND ${EXPECT_EXIT} 0 -o "^sweep .*paper-arm\\.toml: 36 cases, 0 failed$" -o "^1 +[0-9]+ +0\\.0"
                 -- ${BIN} plan ${PROJECT_SOURCE_DIR}/docs/examples/planning/paper-arm.toml --top 3)
add_test(NAME plan.jobs_zero COMMAND ${EXPECT_EXIT} 2 -e "^t800emu: error: --jobs '0' is not a number of threads" -- ${BIN} plan ${HERE}/small.toml --jobs 0)
add_test(NAME plan.refuses_periods COMMAND ${EXPECT_EXIT} 2 -e "^t800emu: error: --periods is not an option of plan" --
         ${BIN} plan ${HERE}/small.toml --periods 5)
add_test(NAME plan.json_needs_plan COMMAND ${EXPECT_EXIT} 2 -e "^t800emu: error: --json is an option of plan, not of run$" --
         ${BIN} run --json x.json)
add_test(NAME plan.csv_missing_folder COMMAND ${EXPECT_EXIT} 2 -e "cannot write .*/no_such_folder/c\\.csv: no folder" --
         ${BIN} plan ${HERE}/failing.toml --csv ${CMAKE_CURRENT_BINARY_DIR}/no_such_folder/c.csv)
add_test(NAME plan.missing_sweep COMMAND ${EXPECT_EXIT} 2 -e "no_such\\.toml: error: cannot open the sweep file$" --
         ${BIN} plan ${HERE}/no_such.toml)

# mpirun -n 2 on this machine gives the serial run's bytes. CI runs as root: OpenMPI refuses
# that unless told.
find_package(MPI COMPONENTS CXX QUIET)
find_program(MPIRUN mpirun)
if(MPIRUN AND MPI_CXX_FOUND)
  add_test(NAME plan.mpirun_2_ranks_same_bytes_as_serial
           COMMAND sh ${HERE}/same_output.sh -- ${BIN} plan ${HERE}/small.toml --jobs 1 --
                   ${MPIRUN} -n 2 --oversubscribe ${BIN} plan ${HERE}/small.toml --jobs 1)
  set(MPI_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  # OpenMPI's plugins, unloaded at MPI_Finalize, leave allocations LeakSanitizer reports (no frame
  # of ours in any of them): leak checking is off for this test only; ASan's other checks stay,
  # and the same code's leaks are checked by the serial runs.
  if(T800EMU_SANITIZE)
    list(APPEND MPI_TEST_ENV "ASAN_OPTIONS=detect_leaks=0")
  endif()
  set_tests_properties(plan.mpirun_2_ranks_same_bytes_as_serial PROPERTIES ENVIRONMENT "${MPI_TEST_ENV}")
endif()

# Bad sweep files: the message, exactly, at its file, line and column.
function(bad_sweep name message)
  add_test(NAME plan.bad.${name} COMMAND sh ${HERE}/bad_sweep.sh ${BIN} ${HERE}/bad/${name}.toml "${HERE}/bad/${name}\\.toml:${message}")
endfunction()
bad_sweep(syntax "1:64: error: Error while parsing array: encountered end-of-file")
bad_sweep(unknown_key "2:1: error: unknown key 'topology' in the sweep \\(expected topologies, cpu_speeds, link_speeds, seed, samples, param, cost, family\\)")
bad_sweep(unknown_param "4:1: error: unknown PARAM 'kq'")
bad_sweep(bad_value "4:12: error: PARAM kp = -5 is out of range \\(expected 0 \\.\\. 1000000\\)")
bad_sweep(bad_choice "3:14: error: controller 'pd' is not known \\(expected paper-2dof or computed-torque or pd-gravity or sliding-mode or pid or adaptive\\)")
bad_sweep(wrong_type "2:8: error: seed is a whole number, found a string")
bad_sweep(empty_range "3:6: error: the grid of 'kp' is empty: to 5 is below from 10")
bad_sweep(empty_list "3:6: error: the value of 'kv' is empty")
bad_sweep(zero_step "3:35: error: step of 'kp' is 0: it must be above 0")
bad_sweep(random_without_samples "3:6: error: 'kp' is random: the family needs samples \\(how many draws\\)")
bad_sweep(bad_cpu_speed "2:19: error: cpu_speeds 21 MHz is not supported \\(expected 17\\.5, 20, 22\\.5, 25, 30, 35\\)")
bad_sweep(unknown_cost_key "5:1: error: cost weight 'worst_trackng_error' is not a figure the cases report \\(expected latency_worst_us, .*, worst_tracking_error_rad, .*\\)")
bad_sweep(log_uniform_from_zero "4:22: error: log_uniform of 'kp' needs low > 0, found 0")
bad_sweep(missing_topology "2:15: error: topology .*no_such\\.top: cannot open file: No such file or directory")
bad_sweep(boolean_value "3:6: error: the value of 'kp' is a string or a number, found a boolean")
bad_sweep(family_unknown_key "4:1: error: unknown key 'controllers' in ..family.. \\(expected name, samples, param\\)")
bad_sweep(param_twice "4:8: error: PARAM 'period\\.us' is given twice")
bad_sweep(grid_too_large "3:35: error: the grid of 'kp' has more than 100000 values")
add_test(NAME plan.sweep_is_a_folder COMMAND ${EXPECT_EXIT} 2 -e "plan: error: cannot open the sweep file: it is a folder$" -- ${BIN} plan ${HERE})

# The progress line, on a terminal only (`script` gives the sweep one, util-linux); with standard
# error a file, nothing. Under the sanitizer a tenth of the periods (15000 take minutes there).
if(T800EMU_SANITIZE)
  set(progress_sweep progress_sanitize.toml)
else()
  set(progress_sweep progress.toml)
endif()
find_program(SCRIPT_COMMAND script)
if(SCRIPT_COMMAND)
  add_test(NAME plan.progress_on_a_terminal
           COMMAND ${EXPECT_EXIT} 0 -o "t800emu: [0-9]+/40 cases \\([0-9]+%\\), [0-9]+ cases/s, [0-9]+ s left"
                   -- ${SCRIPT_COMMAND} -qec "${BIN} plan ${HERE}/${progress_sweep} --jobs 1 --top 1" /dev/null)
endif()
add_test(NAME plan.no_progress_off_a_terminal COMMAND sh -c "\"$0\" plan \"$1\" --jobs 1 --top 1 2>&1 >/dev/null | wc -c | grep -qx 0"
                                                        ${BIN} ${HERE}/${progress_sweep})
