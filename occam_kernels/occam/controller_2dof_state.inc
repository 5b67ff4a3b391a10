-- The 2-DOF controller's workspace: its variables and constants, shared by
-- controller_2dof.occ and tools/bench-controller.occ (each #INCLUDEs it first in its PROC, so
-- that the 32 REAL32 variables take slots 0 to 31, as Controller2Dof's members do).
-- The controller's variables, in Controller2Dof's member order (slots 0 to 31).
REAL32 q1, q2, q1d, q2d, dq1d, dq2d, ddq1d, ddq2d:   -- the sample, in message order
REAL32 q1.old, q2.old:                               -- q(k-1)
REAL32 dq1, dq2, c1, c2, s2, c12, h11, h12, h21, g2: -- level 1
REAL32 a1, a2, c11, c12v, c21, g1:                   -- level 2 (c12v is (e9)'s c12)
REAL32 A1, A2, B1, B2:                               -- level 3
REAL32 tau1, tau2:                                   -- level 4
-- Off-line values and parameters (the C++ R::val constants, in its member order).
VAL REAL32 DT IS 0.001(REAL32):        -- ControllerOptions::period_s, s
VAL REAL32 m1 IS 10.0(REAL32):         -- kg
VAL REAL32 l1 IS 0.5(REAL32):          -- m
VAL REAL32 d1 IS 0.25(REAL32):         -- m
VAL REAL32 j1 IS 0.21(REAL32):         -- kg m^2
VAL REAL32 m2 IS 6.0(REAL32):          -- (e13) M + mL2 = 1 + 5
VAL REAL32 d2 IS 0.23333333(REAL32):   -- (e14) (mL2 dL2 + M l2) / m2 = 1.4 / 6
VAL REAL32 j2 IS 0.101333335(REAL32):  -- (e15) jL2 + I + M (l2 - d2)^2 + mL2 (d2 - dL2)^2
VAL REAL32 g IS 9.81(REAL32):          -- m/s^2
VAL REAL32 kp1 IS 400.0(REAL32):       -- 1/s^2
VAL REAL32 kp2 IS 400.0(REAL32):
VAL REAL32 kv1 IS 40.0(REAL32):        -- 1/s
VAL REAL32 kv2 IS 40.0(REAL32):
VAL REAL32 h22 IS 0.428(REAL32):       -- (e7) m2 d2^2 + j2, in double as the C++ does
VAL REAL32 two IS 2.0(REAL32):         -- the 2 of (e5)
