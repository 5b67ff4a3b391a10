add_library(t800emu_report STATIC run_summary.cpp comparison.cpp)
target_link_libraries(t800emu_report PUBLIC t800emu_options fmt::fmt nlohmann_json::nlohmann_json)
