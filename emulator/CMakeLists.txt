# Layers, each a target; dependencies point down (docs/architecture.md).
add_subdirectory(sim)
add_subdirectory(occam)
add_subdirectory(t800)
add_subdirectory(link)
add_subdirectory(net)
add_subdirectory(report)
add_subdirectory(program)
add_subdirectory(session)
