# The planning level: sweeps of cases through the session, and their ranking (docs/planning.md).
# Not part of the installed package (its file format needs toml++).
find_package(tomlplusplus 3 REQUIRED)
add_library(t800emu_plan STATIC sweep_file.cpp case_set.cpp case_result.cpp case_run.cpp ranking.cpp)
target_link_libraries(t800emu_plan PUBLIC t800emu_session PRIVATE tomlplusplus::tomlplusplus)
