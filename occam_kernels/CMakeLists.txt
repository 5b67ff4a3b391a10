add_library(t800emu_kernels STATIC
  controller_2dof.cpp control_loop.cpp inmos_maths.cpp inmos_maths_real64.cpp
  robot_parameters.cpp robot_plant.cpp programs.cpp pipeline.cpp operations.cpp farm.cpp)
target_link_libraries(t800emu_kernels PUBLIC t800emu_net)
