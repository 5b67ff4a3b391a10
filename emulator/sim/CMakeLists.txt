add_library(t800emu_sim STATIC kernel.cpp process_error.cpp time.cpp)
target_link_libraries(t800emu_sim PUBLIC t800emu_options fmt::fmt)
