-- Level 3 of the 2-DOF controller, untimed: #INCLUDEd by controller_2dof_levels.inc (the
-- single version and the benchmark) and by stage.3 of controller_2dof_pipeline.occ. Needs
-- the names of controller_2dof_state.inc.
-- Level 3: (e16), (e17), (e18), (e19)
A1 := (h11 * a1) + (h12 * a2)
A2 := (h21 * a1) + (h22 * a2)
B1 := (c11 * dq1) + (c12v * dq2)
B2 := c21 * dq1
