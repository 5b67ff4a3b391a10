add_executable(host_tests frame_tests.cpp connection_tests.cpp conversation_tests.cpp)
target_link_libraries(host_tests PRIVATE t800emu_host Boost::headers catch_main)
catch_discover_tests(host_tests TEST_PREFIX "host: ")  # so that ctest -R host runs them all

# The two ends of the host link as processes (docs/real-time.md), loopback only.
add_executable(serve_fuzz serve_fuzz.cpp)
target_link_libraries(serve_fuzz PRIVATE t800emu_host Boost::headers)
foreach(case lockstep realtime python bad_peer plant_quits interrupt)
  add_test(NAME cli.serve_plant_${case} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/serve_plant.sh $<TARGET_FILE:t800emu>
           ${PROJECT_SOURCE_DIR}/topologies ${PROJECT_SOURCE_DIR}/docs/examples/host/plant.py ${case})
endforeach()
add_test(NAME host.serve_fuzz COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/serve_fuzz.sh $<TARGET_FILE:t800emu>
         ${PROJECT_SOURCE_DIR}/topologies $<TARGET_FILE:serve_fuzz> 100000)
set_tests_properties(host.serve_fuzz PROPERTIES TIMEOUT 600)
# Real-time pacing and the server's resident memory are measured while they run: alone, not
# beside another test on the CI's two cores (the test presets run two at once).
foreach(case lockstep realtime python bad_peer plant_quits interrupt)
  set_tests_properties(cli.serve_plant_${case} PROPERTIES RUN_SERIAL TRUE)
endforeach()
set_tests_properties(host.serve_fuzz PROPERTIES RUN_SERIAL TRUE)
