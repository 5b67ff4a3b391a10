-- Level 1 of the 2-DOF controller, untimed: #INCLUDEd by controller_2dof_levels.inc (the
-- single version and the benchmark) and by stage.1 of controller_2dof_pipeline.occ. Needs
-- the names of controller_2dof_state.inc.
-- Level 1: (e1), (e2), COS q2, SIN q2, COS q1, COS (q1 + q2), (e5), (e6), (e12)
dq1 := (q1 - q1.old) / DT
dq2 := (q2 - q2.old) / DT
c2 := COS (q2)
s2 := SIN (q2)
c1 := COS (q1)
c12 := COS (q1 + q2)
h11 := (((m1 * (d1 * d1)) + (m2 * (((l1 * l1) + (d2 * d2)) + (((two * l1) * d2) * c2)))) + j1) + j2
h12 := (m2 * ((d2 * d2) + ((l1 * d2) * c2))) + j2
h21 := h12
g2 := ((g * m2) * d2) * c12
