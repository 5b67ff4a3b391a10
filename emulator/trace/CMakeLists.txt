# Traces of a run for timeline viewers: the recorder (a probe) and its Chrome trace-event JSON
# and VCD forms (docs/traces.md). Above net: it names processors and links by the network's.
add_library(t800emu_trace STATIC recorder.cpp chrome_trace.cpp vcd.cpp trace_file.cpp)
target_link_libraries(t800emu_trace PUBLIC t800emu_net fmt::fmt)
