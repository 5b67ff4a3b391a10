# Topology text format: plain-data model and parser (docs/topology-format.md).
add_library(t800emu_net_topology STATIC topology.cpp)
# The format reads the T800 facts it accepts (speed grades, link speeds, wait states) from the
# cost table, header only: t800emu_t800 is not linked.
target_link_libraries(t800emu_net_topology PUBLIC t800emu_options PRIVATE fmt::fmt)

# The network built from a topology: processors, environment (and links).
add_library(t800emu_net STATIC network.cpp)
target_link_libraries(t800emu_net PUBLIC t800emu_net_topology t800emu_link fmt::fmt)
