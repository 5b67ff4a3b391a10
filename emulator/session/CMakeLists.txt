# The session API: a registry of programs and controllers, Scenario -> report.
add_library(t800emu_session STATIC registry.cpp session.cpp)
target_link_libraries(t800emu_session PUBLIC t800emu_program t800emu_report)
