-- The controller's four levels, each timed by `clock` (t0 before level 1, t1..t4 after each):
-- shared by controller_2dof.occ and tools/bench-controller.occ, #INCLUDEd where the period
-- runs them. Needs the names of controller_2dof_state.inc and TIMER clock, INT t0..t4.
clock ? t0
#INCLUDE "controller_2dof_level1.inc"
clock ? t1
#INCLUDE "controller_2dof_level2.inc"
clock ? t2
#INCLUDE "controller_2dof_level3.inc"
clock ? t3
#INCLUDE "controller_2dof_level4.inc"
clock ? t4
