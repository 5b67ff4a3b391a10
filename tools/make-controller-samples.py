#!/usr/bin/env python3
"""Writes occam_kernels/occam/controller_2dof.samples, the input of controller_2dof.occ.

    python3 tools/make-controller-samples.py > occam_kernels/occam/controller_2dof.samples
    python3 tools/make-controller-samples.py 10000   (more periods, for tools/bench-occam.sh)
    python3 tools/make-controller-samples.py --occam > occam_kernels/occam/controller_2dof_samples.inc
        (the same ten periods as an occam table, for controller_2dof_pipeline.occ: a program
        placed on a network has no keyboard input, docs/topology-format.md "occam programs")

Ten periods, one line each: the 8 sample values q1 q2 q1d q2d dq1d dq2d ddq1d ddq2d as
REAL32 bit patterns, '#' and 8 upper-case hex digits, space-separated (what in.hex in
occam_kernels/occam/io.inc reads). Deterministic: no randomness, no clock.

The choice, documented so that anyone can recompute it:
- period k = 0..9 at t = k * DT, DT = 1 ms (the controller's DT);
- the desired trajectory is the controller's own sine (Paper2Dof::plant, docs/kernels.md):
  q_dj(t) = c_j + a_j sin(2 pi f_j t), c = (0.3, 0.6) rad, a = (0.5, 0.4) rad, f = (0.5, 0.8) Hz,
  with its exact derivatives dq_dj = a_j w_j cos(w_j t), ddq_dj = -a_j w_j^2 sin(w_j t)
  (at t = 0 that is -0.0, #80000000, kept as the formula gives it);
- the measured positions trail it by a tracking error that decays by 0.9 a period:
  q_j = q_dj + e_j 0.9^k, e = (0.01, -0.02) rad, so the velocities of (e1)-(e2) differ from
  the desired ones and every term of (e3)-(e4) is non-zero;
- each value is computed in double and rounded to the nearest REAL32 (struct 'f').
"""
import math
import struct
import sys

DT = 1e-3
PERIODS = 10
CENTRE = (0.3, 0.6)
AMPLITUDE = (0.5, 0.4)
FREQUENCY_HZ = (0.5, 0.8)
ERROR = (0.01, -0.02)
DECAY = 0.9


def real32_bits(x):
    return struct.unpack("<I", struct.pack("<f", x))[0]


def sample(k):
    t = k * DT
    q, qd, dqd, ddqd = [], [], [], []
    for j in range(2):
        w = 2 * math.pi * FREQUENCY_HZ[j]
        desired = CENTRE[j] + AMPLITUDE[j] * math.sin(w * t)
        qd.append(desired)
        dqd.append(AMPLITUDE[j] * w * math.cos(w * t))
        ddqd.append(-AMPLITUDE[j] * w * w * math.sin(w * t))
        q.append(desired + ERROR[j] * DECAY**k)
    return q + qd + dqd + ddqd  # q1 q2 q1d q2d dq1d dq2d ddq1d ddq2d


def occam_table():
    rows = [", ".join(f"#{real32_bits(v):08X}" for v in sample(k)) for k in range(PERIODS)]
    sys.stdout.write("-- Written by tools/make-controller-samples.py --occam: controller_2dof.samples as an occam\n"
                     "-- table, each row one period's 8 REAL32 bit patterns q1 q2 q1d q2d dq1d dq2d ddq1d ddq2d.\n")
    sys.stdout.write(f"VAL INT periods IS {PERIODS}:\n")
    sys.stdout.write("VAL [periods][8]INT samples IS\n")
    for k, row in enumerate(rows):
        sys.stdout.write(("  [[" if k == 0 else "   [") + row + ("]]:\n" if k + 1 == len(rows) else "],\n"))


def main():
    if sys.argv[1:] == ["--occam"]:
        occam_table()
        return
    # an optional count of periods (the benchmark, tools/bench-occam.sh, asks for more)
    periods = int(sys.argv[1]) if len(sys.argv) > 1 else PERIODS
    for k in range(periods):
        sys.stdout.write(" ".join(f"#{real32_bits(v):08X}" for v in sample(k)) + "\n")


if __name__ == "__main__":
    main()
