# Bad inputs (docs/reliability.md, "The bad-input corpus"): every file here is a malformed or
# hostile topology, run through the real t800emu binary. Each case checks the exit code (2 for
# input and usage errors), the message on standard error (file:line:column for file errors),
# and, with expect_exit.sh -n, that nothing was written: standard output empty, and a second run
# with --output leaves no report and no temporary file.
set(EXPECT_EXIT sh ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh)
set(T800EMU_BIN $<TARGET_FILE:t800emu>)
set(CORPUS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(CORPUS_FILES_TESTED "")

# corpus_file(FILE LINE COLUMN MESSAGE): `t800emu run FILE` fails with exit 2 and the one-line
# message "FILE:LINE:COLUMN: error: MESSAGE" (MESSAGE is an extended regular expression).
function(corpus_file file line column message)
  string(REGEX REPLACE "\\.[a-z]+$" "" name ${file})
  string(REPLACE "." "\\." file_re ${file})
  add_test(NAME corpus.${name}
           COMMAND ${EXPECT_EXIT} 2 -n -e "^${CORPUS_DIR}/${file_re}:${line}:${column}: error: ${message}$" --
                   ${T800EMU_BIN} run ${CORPUS_DIR}/${file})
  set(CORPUS_FILES_TESTED ${CORPUS_FILES_TESTED} ${file} PARENT_SCOPE)
endfunction()

# corpus_cli(NAME CODE MESSAGE ARG...): t800emu ARG... fails with CODE and MESSAGE on stderr.
function(corpus_cli name code message)
  add_test(NAME corpus.cli.${name} COMMAND ${EXPECT_EXIT} ${code} -n -e "${message}" -- ${T800EMU_BIN} ${ARGN})
endfunction()

# ---------------------------------------------------------------------- the file as a whole
corpus_file(empty.top 1 1 "file is empty \\(no statements\\)")
corpus_file(comments_only.top 1 1 "file is empty \\(no statements\\)")
corpus_file(missing_program.top 1 1 "missing PROGRAM line")

# ---------------------------------------------------------------------------- truncated files
corpus_file(truncated_node.top 2 22 "expected the processor speed in MHz after SPEED, found end of line")
corpus_file(truncated_connect.top 2 36 "expected '\\[' after \\[link\\], found end of line")
corpus_file(truncated_par.top 2 1 "PAR has no body \\(expected the next lines indented to column 3\\)")
corpus_file(truncated_val.top 1 11 "expected ':' at the end of the VAL, found end of line")

# -------------------------------------------------------------------------- bytes and lines
corpus_file(binary_garbage.bin 1 2 "invalid UTF-8 byte 0x9B")
corpus_file(nul_byte.top 1 9 "control character 0x00 is not allowed")
corpus_file(control_character.top 1 16 "control character 0x01 is not allowed")
corpus_file(invalid_utf8_comment.top 1 7 "invalid UTF-8 byte 0xC3")
corpus_file(overlong_utf8_comment.top 1 28 "invalid UTF-8 byte 0xC0")
corpus_file(utf8_outside_comment.top 1 9 "non-ASCII character outside a comment")
corpus_file(long_line.top 1 4097 "line is longer than 4096 bytes")
corpus_file(tab_indentation.top 3 1 "tab in indentation \\(use spaces\\)")
corpus_file(unknown_keyword.top 1 1
            "unknown statement 'SEQ' \\(expected VAL, NODE, CONNECT, PAR, PROGRAM, PLACE or PARAM\\)")
corpus_file(lower_case_keyword.top 1 1 "unknown statement 'node' \\(keywords are upper case: NODE\\)")

# ------------------------------------------------------------------------------- numbers
corpus_file(huge_number.top 1 10 "integer 99999999999999999999 does not fit in 64 bits")
corpus_file(int32_overflow.top 1 2 "value 4294967295 is outside the INT32 range")
corpus_file(multiply_overflow.top 1 23 "integer overflow \\(the value does not fit in 64 bits\\)")
corpus_file(division_by_zero.top 2 13 "division by zero")
corpus_file(deep_expression.top 1 74 "expression is nested too deeply \\(limit 64\\)")
corpus_file(unknown_name.top 2 20 "unknown name k in expression")

# ---------------------------------------------------------------------------- processors
corpus_file(negative_array_size.top 1 2 "array size -1 is out of range \\(expected 1..4096\\)")
corpus_file(zero_array_size.top 1 2 "array size 0 is out of range \\(expected 1..4096\\)")
corpus_file(array_too_large.top 1 2 "array size 5000 is out of range \\(expected 1..4096\\)")
corpus_file(too_many_processors.top 2 6 "more than 4096 processors in the network")
corpus_file(duplicate_node.top 2 6 "node cpu is already declared at line 1")
corpus_file(bad_processor_speed.top 1 23
            "processor speed 21 MHz is not supported \\(expected 17.5, 20, 22.5, 25, 30 or 35\\)")
corpus_file(bad_processor_type.top 1 12 "unknown processor type 'T900' \\(expected T800 or T805\\)")
corpus_file(wait_with_onchip.top 1 31 "WAIT needs MEMORY external or CODE external \\(on-chip memory has no wait states\\)")
corpus_file(unknown_node.top 3 21 "unknown node cpo")
corpus_file(processor_without_process.top 2 6 "processor idle has no process placed")

# --------------------------------------------------------------------------------- links
corpus_file(link_out_of_range.top 2 20 "link index 4 is out of range \\(expected 0..3\\)")
corpus_file(negative_link.top 2 20 "link index -1 is out of range \\(expected 0..3\\)")
corpus_file(node_index_out_of_range.top 2 28 "index 2 is out of range for n \\(expected 0..1\\)")
corpus_file(link_connected_twice.top 3 26 "link 0 of n\\[0\\] is already connected at line 2")
corpus_file(link_to_itself.top 2 23 "link 2 of a is connected to itself")
corpus_file(bad_link_speed.top 2 46 "link speed 15 Mbit/s is not supported \\(expected 5, 10 or 20\\)")
corpus_file(channel_not_joined.top 7 3
            "channel hop\\[2\\] from level\\[1\\] to level\\[2\\] cannot be joined: no free link connects them")

# ---------------------------------------------------------------------------- replicators
corpus_file(nested_replicators.top 66 129 "PAR is nested too deeply \\(limit 64\\)")
corpus_file(replicator_explosion.top 6 7 "more than 1000000 statements after expanding replicators")
corpus_file(negative_replicator_count.top 2 15 "replicator count -1 is negative")
corpus_file(too_many_places.top 3 3 "more than 16384 processes placed")

# ---------------------------------------------------------------- programs and parameters
corpus_file(unknown_program.top 3 9 "unknown program 'hypercube' \\(expected one of: single, pipeline, farm, occam\\)")
corpus_file(unknown_process.top 3 1 "program single has no process 'ctrl' \\(it has: controller\\)")
corpus_file(second_program.top 3 1 "second PROGRAM line \\(the first is at line 2\\)")
corpus_file(duplicate_param.top 5 7 "PARAM periods is already set at line 4")
corpus_file(unknown_param.top 4 7 "unknown PARAM 'perods'")
corpus_file(param_periods_zero.top 4 17 "PARAM periods = 0 is out of range \\(expected 1 .. 100000000\\)")
corpus_file(param_periods_huge.top 4 17 "PARAM periods: '1e99' is not a whole number")
corpus_file(param_periods_negative.top 4 17 "PARAM periods = -5 is out of range \\(expected 1 .. 100000000\\)")
corpus_file(time_overflow.top 6 17
            "PARAM periods = 100000000 of 1000000 us is more emulated time than the limit of 9223372 s")


# ------------------------------------------------------------------------- files and paths
add_test(NAME corpus.nonexistent_file
         COMMAND ${EXPECT_EXIT} 2 -n -e "^${CORPUS_DIR}/no_such_file\\.top: error: cannot open file: No such file or directory$" --
                 ${T800EMU_BIN} run ${CORPUS_DIR}/no_such_file.top)
add_test(NAME corpus.directory_as_file
         COMMAND ${EXPECT_EXIT} 2 -n -e "^${CORPUS_DIR}: error: cannot read file: Is a directory$" --
                 ${T800EMU_BIN} run ${CORPUS_DIR})
# A file one byte over 16 MiB, made at test time (not kept in the repository).
set(HUGE_FILE ${CMAKE_CURRENT_BINARY_DIR}/huge_file.top)
add_test(NAME corpus.make_huge_file
         COMMAND sh -c "yes -- '-- filler' | head -c 16777217 >'${HUGE_FILE}'")
set_tests_properties(corpus.make_huge_file PROPERTIES FIXTURES_SETUP corpus_huge_file)
add_test(NAME corpus.huge_file
         COMMAND ${EXPECT_EXIT} 2 -n -e "^${HUGE_FILE}:1:1: error: file is larger than 16 MiB \\(16777216 bytes\\)$" --
                 ${T800EMU_BIN} run ${HUGE_FILE})
set_tests_properties(corpus.huge_file PROPERTIES FIXTURES_REQUIRED corpus_huge_file)

# One top-level PAR of 300 lines of 2000-term sums (1.2 MB): more tokens than the parser holds.
set(LONG_PAR_FILE ${CMAKE_CURRENT_BINARY_DIR}/par_too_long.top)
add_test(NAME corpus.make_par_too_long
         COMMAND sh -c "sum=$(yes 1 | head -n 2000 | paste -sd+) && { echo 'NODE cpu : T800' && echo 'PAR i = 0 FOR 1' && yes \"  PLACE p[$sum] ON cpu\" | head -n 300; } >'${LONG_PAR_FILE}'")
set_tests_properties(corpus.make_par_too_long PROPERTIES FIXTURES_SETUP corpus_par_too_long)
add_test(NAME corpus.par_too_long
         COMMAND ${EXPECT_EXIT} 2 -n
                 -e "^${LONG_PAR_FILE}:252:3: error: PAR is too long \\(more than 1000000 tokens in one top-level PAR\\)$" --
                 ${T800EMU_BIN} run ${LONG_PAR_FILE})
set_tests_properties(corpus.par_too_long PROPERTIES FIXTURES_REQUIRED corpus_par_too_long)

# ------------------------------------------------------------------ command-line values
set(PERIODS_RANGE "\\(expected 1 \\.\\. 100000000\\)")
corpus_cli(periods_minus_1 2 "^t800emu: error: --periods -1 is out of range ${PERIODS_RANGE}$" --periods -1)
corpus_cli(periods_0 2 "^t800emu: error: --periods 0 is out of range ${PERIODS_RANGE}$" --periods 0)
corpus_cli(periods_too_many 2 "^t800emu: error: --periods 100000001 is out of range ${PERIODS_RANGE}$" --periods 100000001)
corpus_cli(periods_beyond_64_bits 2 "^t800emu: error: --periods 99999999999999999999999 is out of range ${PERIODS_RANGE}$"
           --periods 99999999999999999999999)
corpus_cli(periods_1e99 2 "^t800emu: error: --periods '1e99' is not a whole number ${PERIODS_RANGE}$" --periods 1e99)
corpus_cli(periods_fraction 2 "^t800emu: error: --periods '2.5' is not a whole number ${PERIODS_RANGE}$" --periods 2.5)
corpus_cli(periods_empty 2 "^t800emu: error: the required argument for option '--periods' is missing$" --periods "")
corpus_cli(periods_missing_value 2 "^t800emu: error: the required argument for option '--periods' is missing$" --periods)
corpus_cli(periods_twice 2 "^t800emu: error: option '--periods' cannot be specified more than once$"
           --periods 1 --periods 2)
set(MAX_TIME_RANGE "\\(expected 0\\.000001 \\.\\. 100000 s\\)")
corpus_cli(max_time_nan 2 "^t800emu: error: --max-time 'nan' is not a number of seconds$" --max-time nan)
corpus_cli(max_time_inf 2 "^t800emu: error: --max-time 'inf' is not a number of seconds$" --max-time inf)
corpus_cli(max_time_negative 2 "^t800emu: error: --max-time -1 is out of range ${MAX_TIME_RANGE}$" --max-time -1)
corpus_cli(max_time_tiny 2 "^t800emu: error: --max-time 1e-9 is out of range ${MAX_TIME_RANGE}$" --max-time 1e-9)
corpus_cli(max_time_1e999 2 "^t800emu: error: --max-time 1e999 is out of range ${MAX_TIME_RANGE}$" --max-time 1e999)
corpus_cli(max_time_word 2 "^t800emu: error: --max-time 'soon' is not a number of seconds$" --max-time soon)
corpus_cli(unknown_option 2 "^t800emu: error: unrecognised option '--frobnicate'$" --frobnicate)
corpus_cli(format_xml 2 "^t800emu: error: --format 'xml' is not known \\(expected text or json\\)$" --format xml)
corpus_cli(unknown_command 2 "^t800emu: error: unknown command 'frobnicate' \\(expected run, compare, graph, kernels, costs, eval, plan, serve, plant or check\\)$"
           frobnicate ${CORPUS_DIR}/empty.top)
# and an emulation error (exit 1) writes no report either
corpus_cli(time_bound_writes_nothing 1 "^t800emu: stopped at the time bound of 0\\.000500 s emulated" --max-time 0.0005)

# Every file in the corpus has a case above.
file(GLOB corpus_files RELATIVE ${CORPUS_DIR} ${CORPUS_DIR}/*.top ${CORPUS_DIR}/*.bin)
foreach(f IN LISTS corpus_files)
  if(NOT f IN_LIST CORPUS_FILES_TESTED)
    message(FATAL_ERROR "tests/corpus/${f} has no corpus_file() case in tests/corpus/CMakeLists.txt")
  endif()
endforeach()
