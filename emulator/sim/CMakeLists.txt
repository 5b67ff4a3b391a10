add_library(t800emu_sim STATIC kernel.cpp time.cpp)
target_link_libraries(t800emu_sim PUBLIC t800emu_options fmt::fmt)
