# Documentation that shows a topology must show one that runs.
add_test(NAME docs.topology_format_examples_run
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_examples.sh $<TARGET_FILE:t800emu> ${PROJECT_SOURCE_DIR}/docs/topology-format.md)
