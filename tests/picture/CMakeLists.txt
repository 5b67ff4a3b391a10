# Pictures (docs/pictures.md): the layout worked out by hand (picture_tests), the command line's
# --svg and --html, and each picture rendered in a real browser, headless Chromium from Debian
# (tools/install-deps.sh installs it), the PNG checked for its size, ink and colours.
add_executable(picture_tests picture_tests.cpp)
target_link_libraries(picture_tests PRIVATE t800emu_picture catch_main)
catch_discover_tests(picture_tests)

set(EXPECT_EXIT sh ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh)
set(BIN $<TARGET_FILE:t800emu>)
set(TOP ${PROJECT_SOURCE_DIR}/topologies)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${OUT})
function(picture_cli_test name code)
  add_test(NAME picture.cli.${name} COMMAND ${EXPECT_EXIT} ${code} ${ARGN})
endfunction()

add_test(NAME picture.cli.run_svg_and_html
         COMMAND sh -c "rm -f \"$3/r.svg\" \"$3/r.html\" && \"$1\" run \"$2/farm3.top\" --periods 3 --svg \"$3/r.svg\" --html \"$3/r.html\" >/dev/null \
&& head -c 38 \"$3/r.svg\" | grep -q '^<?xml version=\"1.0\" encoding=\"UTF-8\"?>' && grep -q '<title>master (' \"$3/r.svg\" \
&& grep -q '^<pre>t800emu ' \"$3/r.html\" && grep -q '<svg xmlns=' \"$3/r.html\"" sh ${BIN} ${TOP} ${OUT})
add_test(NAME picture.cli.same_bytes_twice
         COMMAND sh -c "for i in 1 2; do \"$1\" compare \"$2/single.top\" \"$2/pipeline4.top\" --periods 3 --svg \"$3/c$i.svg\" --html \"$3/c$i.html\" \
>/dev/null || exit 1; \"$1\" run \"$2/pipeline4.top\" --periods 3 --svg \"$3/r$i.svg\" >/dev/null || exit 1; done \
&& cmp \"$3/c1.svg\" \"$3/c2.svg\" && cmp \"$3/c1.html\" \"$3/c2.html\" && cmp \"$3/r1.svg\" \"$3/r2.svg\"" sh ${BIN} ${TOP} ${OUT})
# compare --html: the table, the comparison and one timeline per topology.
add_test(NAME picture.cli.compare_html_sections
         COMMAND sh -c "\"$1\" compare \"$2/single.top\" \"$2/farm3.top\" --periods 3 --html \"$3/ch.html\" >/dev/null \
&& grep -q '^<h2>Comparison</h2>' \"$3/ch.html\" && grep -q '^<h2>Timeline: single.top</h2>' \"$3/ch.html\" \
&& grep -q '^<h2>Timeline: farm3.top</h2>' \"$3/ch.html\" && [ $(grep -c '^<svg xmlns=' \"$3/ch.html\") -eq 3 ]" sh ${BIN} ${TOP} ${OUT})
# A run that fails still gets its page: why, and the timeline up to the failure.
add_test(NAME picture.cli.failed_run_page
         COMMAND sh -c "rm -f \"$2/f.html\"; \"$1\" --max-time 0.0015 --html \"$2/f.html\" >/dev/null 2>&1; rc=$?; [ $rc -eq 1 ] \
&& grep -q '^<h2>The emulation failed</h2>' \"$2/f.html\" && grep -q '<svg xmlns=' \"$2/f.html\"" sh ${BIN} ${OUT})
picture_cli_test(svg_missing_folder 2 -e "^t800emu: error: cannot write /nonexistent-t800emu/t\\.svg: folder /nonexistent-t800emu does not exist$" -n
                 -- ${BIN} --periods 2 --svg /nonexistent-t800emu/t.svg)
picture_cli_test(html_missing_folder 2 -e "^t800emu: error: cannot write /nonexistent-t800emu/t\\.html: folder /nonexistent-t800emu does not exist$" -n
                 -- ${BIN} compare ${TOP}/single.top ${TOP}/farm3.top --html /nonexistent-t800emu/t.html)
picture_cli_test(svg_not_for_costs 2 -e "^t800emu: error: --trace, --vcd, --svg, --html and --trace-periods apply to run and compare, not costs$" -n
                 -- ${BIN} costs --svg t.svg)
picture_cli_test(trace_periods_with_svg 0 -- ${BIN} --periods 4 --trace-periods 2:2 --svg ${OUT}/p.svg)
picture_cli_test(trace_periods_compare_svg 2 -e "^t800emu: error: --trace-periods needs --trace, --vcd or --html$" -n
                 -- ${BIN} compare ${TOP}/single.top ${TOP}/farm3.top --svg ${OUT}/x.svg --trace-periods 1:2)
# A window past the run's end draws an empty timeline that says so.
add_test(NAME picture.cli.window_past_the_run
         COMMAND sh -c "\"$1\" --periods 3 --trace-periods 1000:1 --svg \"$2/past.svg\" >/dev/null && grep -q 'no period of the window 1000:1 ran' \"$2/past.svg\""
         sh ${BIN} ${OUT})
picture_cli_test(help 0 -o "--svg arg" -o "--html arg" -- ${BIN} --help)

# In a real browser. Colours (emulator/picture/palette.hpp) that must show: the first process
# kind's blue, level 1's green, link data's orange and ack's light blue, another process kind's green.
find_program(CHROMIUM_PROGRAM chromium REQUIRED)
find_package(PNG REQUIRED)
add_executable(png_check png_check.cpp)
target_link_libraries(png_check PRIVATE PNG::PNG)
set(RENDER sh ${CMAKE_CURRENT_SOURCE_DIR}/render_test.sh $<TARGET_FILE:png_check>)
function(render_test name file)
  add_test(NAME picture.render.${name} COMMAND ${RENDER} ${OUT}/${file} ${ARGN})
  set_tests_properties(picture.render.${name} PROPERTIES ENVIRONMENT "CHROMIUM=${CHROMIUM_PROGRAM}" TIMEOUT 300)
endfunction()
render_test(single_timeline single.svg "#4e79a7" "#8cd17d" -- ${BIN} --periods 3 --svg ${OUT}/single.svg)
render_test(farm3_timeline farm3.svg "#4e79a7" "#59a14f" "#f28e2b" "#a0cbe8" -- ${BIN} run ${TOP}/farm3.top --periods 3 --svg ${OUT}/farm3.svg)
render_test(compare compare.svg "#4e79a7" "#f28e2b" --
            ${BIN} compare ${TOP}/single.top ${TOP}/pipeline4.top ${TOP}/farm7.top --periods 3 --svg ${OUT}/compare.svg)
render_test(run_page run.html "#4e79a7" "#8cd17d" -- ${BIN} --periods 3 --html ${OUT}/run.html)
render_test(compare_page compare.html "#4e79a7" "#f28e2b" "#a0cbe8" --
            ${BIN} compare ${TOP}/single.top ${TOP}/farm3.top --periods 3 --html ${OUT}/compare.html)
