# Determinism (docs/reliability.md): every shipped topology, and the embedded default, runs twice
# in each report format and must give byte-identical reports. The glob is re-run at build time
# (CONFIGURE_DEPENDS), so a new topologies/*.top gets its tests without editing this file.
set(T800EMU_BIN $<TARGET_FILE:t800emu>)
set(SAME_TWICE sh ${CMAKE_CURRENT_SOURCE_DIR}/same_output_twice.sh)
set(DETERMINISM_PERIODS 20)

file(GLOB shipped_topologies CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/topologies/*.top)
if(NOT shipped_topologies)
  message(FATAL_ERROR "no topologies/*.top found for the determinism tests")
endif()
foreach(format text json)
  add_test(NAME reliability.same_report_twice.embedded.${format}
           COMMAND ${SAME_TWICE} ${T800EMU_BIN} - ${format} ${DETERMINISM_PERIODS})
  foreach(topology IN LISTS shipped_topologies)
    get_filename_component(name ${topology} NAME_WE)
    add_test(NAME reliability.same_report_twice.${name}.${format}
             COMMAND ${SAME_TWICE} ${T800EMU_BIN} ${topology} ${format} ${DETERMINISM_PERIODS})
  endforeach()
endforeach()

# The checker must be able to fail: a "program" whose output changes between runs.
add_test(NAME reliability.same_report_twice_rejects_a_difference
         COMMAND ${SAME_TWICE} ${CMAKE_CURRENT_SOURCE_DIR}/changing_output.sh - text 1)
set_tests_properties(reliability.same_report_twice_rejects_a_difference PROPERTIES WILL_FAIL TRUE)
