# The robot simulator (issue 12): ideal timing against a reference written in the test, energy,
# latency acting on the robot, sensors, saturation, mismatch, trajectories and their errors.
add_executable(plant_tests plant_tests.cpp)
target_link_libraries(plant_tests PRIVATE t800emu_app catch_main)
target_compile_definitions(plant_tests PRIVATE T800EMU_TOPOLOGY_DIR="${PROJECT_SOURCE_DIR}/topologies")
catch_discover_tests(plant_tests)

# From the command line: a CSV trajectory runs; bad ones and bad PARAM values exit 2 with the
# place (tests/cli/expect_exit.sh).
set(EXPECT_EXIT sh ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh)
set(BIN $<TARGET_FILE:t800emu>)
set(SINGLE ${PROJECT_SOURCE_DIR}/topologies/single.top)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
function(plant_cli_test name code)
  add_test(NAME plant.cli.${name} COMMAND ${EXPECT_EXIT} ${code} ${ARGN})
endfunction()
plant_cli_test(csv_runs 0 -o "joint 2: RMS error = " -- ${BIN} run ${SINGLE} --periods 100 --param trajectory=csv --param trajectory.file=${DATA}/good.csv)
plant_cli_test(quintic_runs 0 -o "^  \"rms_error_1_rad\": " -- ${BIN} run ${SINGLE} --periods 100 --format json --param trajectory=quintic
               --param trajectory.to=1,1.2 --param trajectory.duration.s=0.05)
plant_cli_test(csv_bad_number 2 -e "bad_number\\.csv:4:9: .*'x6' is not a finite number" -n --
               ${BIN} run ${SINGLE} --periods 10 --param trajectory=csv --param trajectory.file=${DATA}/bad_number.csv)
plant_cli_test(csv_short_row 2 -e "short_row\\.csv:3:1: .*2 fields where the first row has 3" -n --
               ${BIN} run ${SINGLE} --periods 10 --param trajectory=csv --param trajectory.file=${DATA}/short_row.csv)
plant_cli_test(csv_time 2 -e "time_not_increasing\\.csv:3:1: .*time 0\\.5 is not after the previous row's 0\\.5" -n --
               ${BIN} run ${SINGLE} --periods 10 --param trajectory=csv --param trajectory.file=${DATA}/time_not_increasing.csv)
plant_cli_test(csv_missing 2 -e "no_such\\.csv.*cannot open the trajectory file" -n --
               ${BIN} run ${SINGLE} --periods 10 --param trajectory=csv --param trajectory.file=${DATA}/no_such.csv)
plant_cli_test(csv_without_file 2 -e "PARAM trajectory = csv needs PARAM trajectory.file" -n -- ${BIN} run ${SINGLE} --periods 10 --param trajectory=csv)
plant_cli_test(trajectory_bogus 2 -e "trajectory 'spiral' is not known" -n -- ${BIN} run ${SINGLE} --param trajectory=spiral)
plant_cli_test(timing_bogus 2 -e "plant.timing 'late' is not known" -n -- ${BIN} run ${SINGLE} --param plant.timing=late)
plant_cli_test(step_zero 2 -e "--param plant.step.us=0 is out of range" -n -- ${BIN} run ${SINGLE} --param plant.step.us=0)
plant_cli_test(noise_negative 2 -e "--param sensor.noise.rad=-1 is out of range" -n -- ${BIN} run ${SINGLE} --param sensor.noise.rad=-1)
plant_cli_test(encoder_fraction 2 -e "sensor.encoder.counts: '10.5' is not a whole number" -n -- ${BIN} run ${SINGLE} --param sensor.encoder.counts=10.5)
plant_cli_test(mass_scale_zero 2 -e "--param plant.mass.scale=0 is out of range" -n -- ${BIN} run ${SINGLE} --param plant.mass.scale=0)
plant_cli_test(quintic_wrong_length 2 -e "PARAM trajectory.to has 3 values; the robot has 2 joints" -n --
               ${BIN} run ${SINGLE} --param trajectory=quintic --param trajectory.to=1,2,3)
plant_cli_test(quintic_not_angle 2 -e "PARAM trajectory.from: 'a' is not an angle" -n --
               ${BIN} run ${SINGLE} --param trajectory=quintic --param trajectory.from=0.1,a)
plant_cli_test(kelly_on_puma 2 -e "PARAM trajectory = kelly is for a 2-joint arm; robot puma560 has 6 joints" -n --
               ${BIN} run ${PROJECT_SOURCE_DIR}/topologies/puma560-single.top --param trajectory=kelly)
