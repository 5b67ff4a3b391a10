# The occam 2 front end (docs/occam.md): per-construct parse and check tests (Catch2), the
# good programs that must check clean, and the bad-program corpus through `t800emu check`.
add_executable(occam2_tests lexer_tests.cpp parser_tests.cpp checker_tests.cpp)
target_link_libraries(occam2_tests PRIVATE t800emu_occam2 catch_main)
target_compile_definitions(occam2_tests PRIVATE OCCAM2_GOOD_DIR="${CMAKE_CURRENT_SOURCE_DIR}/good")
catch_discover_tests(occam2_tests TEST_PREFIX "occam2.")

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
foreach(program commstime sieve sort_pump ring controller_2dof)
  add_test(NAME occam2.shipped.${program}
           COMMAND ${EXPECT_CHECK} 0 "" ${T800EMU_BIN} check ${SHIPPED_DIR}/${program}.occ)
endforeach()
add_test(NAME occam2.shipped.controller_is_the_cpp COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check-controller-occam.py)
add_test(NAME occam2.shipped.controller_samples
         COMMAND sh -c "python3 \"$1\" | cmp - \"$2\"" sh ${PROJECT_SOURCE_DIR}/tools/make-controller-samples.py
                 ${SHIPPED_DIR}/controller_2dof.samples)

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
