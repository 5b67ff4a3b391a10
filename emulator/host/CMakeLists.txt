# The host link's wire protocol: no dependency on the emulator's other layers, so a plant (or
# a fuzzer) links it alone.
add_library(t800emu_host STATIC frame.cpp)
target_link_libraries(t800emu_host PUBLIC t800emu_options fmt::fmt)
