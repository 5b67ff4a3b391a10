add_library(t800emu_t800 STATIC clock.cpp processor.cpp)
target_link_libraries(t800emu_t800 PUBLIC t800emu_occam)
