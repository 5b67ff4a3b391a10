# The InMos serial link model (architecture.md §4): wires, packets, link engines.
add_library(t800emu_link STATIC link.cpp)
target_link_libraries(t800emu_link PUBLIC t800emu_t800)
