-- The controller's four levels, each timed by `clock` (t0 before level 1, t1..t4 after each):
-- shared by controller_2dof.occ and tools/bench-controller.occ, #INCLUDEd where the period
-- runs them. Needs the names of controller_2dof_state.inc and TIMER clock, INT t0..t4.
clock ? t0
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
clock ? t1
-- Level 2: (e3), (e4), (e8), (e9), (e10), (e11); c22 = 0.
-- The C++ -m2 * l1 is (-m2) * l1, the negation of the constant m2 folded at
-- compile time (costed.hpp, unary minus of a constant); written so here.
a1 := (ddq1d - (kv1 * (dq1 - dq1d))) - (kp1 * (q1 - q1d))
a2 := (ddq2d - (kv2 * (dq2 - dq2d))) - (kp2 * (q2 - q2d))
c11 := ((((-m2) * l1) * d2) * dq2) * s2
c12v := ((((-m2) * l1) * d2) * s2) * (dq1 + dq2)
c21 := (((m2 * l1) * d2) * dq1) * s2
g1 := g2 + ((((m1 * d1) + (m2 * l1)) * g) * c1)
clock ? t2
-- Level 3: (e16), (e17), (e18), (e19)
A1 := (h11 * a1) + (h12 * a2)
A2 := (h21 * a1) + (h22 * a2)
B1 := (c11 * dq1) + (c12v * dq2)
B2 := c21 * dq1
clock ? t3
-- Level 4: (e20), (e21)
tau1 := (A1 + B1) + g1
tau2 := (A2 + B2) + g2
clock ? t4
