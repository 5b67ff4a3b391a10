-- Level 2 of the 2-DOF controller, untimed: #INCLUDEd by controller_2dof_levels.inc (the
-- single version and the benchmark) and by stage.2 of controller_2dof_pipeline.occ. Needs
-- the names of controller_2dof_state.inc.
-- Level 2: (e3), (e4), (e8), (e9), (e10), (e11); c22 = 0.
-- The C++ -m2 * l1 is (-m2) * l1, the negation of the constant m2 folded at
-- compile time (costed.hpp, unary minus of a constant); written so here.
a1 := (ddq1d - (kv1 * (dq1 - dq1d))) - (kp1 * (q1 - q1d))
a2 := (ddq2d - (kv2 * (dq2 - dq2d))) - (kp2 * (q2 - q2d))
c11 := ((((-m2) * l1) * d2) * dq2) * s2
c12v := ((((-m2) * l1) * d2) * s2) * (dq1 + dq2)
c21 := (((m2 * l1) * d2) * dq1) * s2
g1 := g2 + ((((m1 * d1) + (m2 * l1)) * g) * c1)
