-- Level 4 of the 2-DOF controller, untimed: #INCLUDEd by controller_2dof_levels.inc (the
-- single version and the benchmark) and by stage.4 of controller_2dof_pipeline.occ. Needs
-- the names of controller_2dof_state.inc.
-- Level 4: (e20), (e21)
tau1 := (A1 + B1) + g1
tau2 := (A2 + B2) + g2
