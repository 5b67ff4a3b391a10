# The shipped kernels: the paper's controller, the INMOS maths library, the robot, and the
# programs that map any registered controller (single, pipeline, farm).
add_library(t800emu_kernels STATIC
  controllers/controller_2dof.cpp controllers/operations.cpp controllers/paper_2dof.cpp
  controllers/newton_euler.cpp controllers/computed_torque.cpp controllers/inverse_dynamics_eval.cpp controllers/adaptive.cpp controllers/planar_closed_form.cpp
  maths/inmos_maths.cpp maths/inmos_maths_real64.cpp maths/ieee64_quotrem.cpp maths/call_cost.cpp maths/maths_routines.cpp maths/ieee_recommended.cpp
  maths/real_idiv.cpp maths/real64_op.cpp maths/inmos_maths_dtan.cpp maths/inmos_maths_datan.cpp maths/inmos_maths_dpower.cpp
  maths/inmos_real32_support.cpp maths/inmos_maths_atan.cpp maths/inmos_maths_asin_acos.cpp maths/inmos_maths_exp_log.cpp maths/inmos_maths_hyperbolic.cpp maths/inmos_maths_dasin_dacos.cpp
  maths/ieee32_op.cpp maths/inmos_maths_tan.cpp maths/inmos_maths_power.cpp
  maths/inmos_real64_support.cpp maths/dargument_reduce.cpp
  maths/inmos_maths_dexp_dlog.cpp maths/inmos_maths_dhyperbolic.cpp
  robot/robot_plant.cpp robot/robot_model.cpp robot/rigid_body_dynamics.cpp robot/trajectory.cpp robot/robot_simulator.cpp robot/plant_settings.cpp
  programs/periodic.cpp programs/single.cpp programs/pipeline.cpp programs/farm.cpp programs/shipped.cpp)
target_link_libraries(t800emu_kernels PUBLIC t800emu_session)
