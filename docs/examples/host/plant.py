#!/usr/bin/env python3
"""A plant for `t800emu serve`, in Python's standard library only (docs/real-time.md).

The paper's 2-DOF arm (its section 2.4: link 2 carries a 1 kg load), integrated with RK4 at a
0.1 ms step, answering the emulator's requests over the host link's protocol
(docs/host-protocol.md). Each torque is held from the emulated instant its outputs frame gives.

    t800emu serve topologies/single-host.top --listen 127.0.0.1:5000 &
    python3 docs/examples/host/plant.py 127.0.0.1 5000
"""
import math
import socket
import struct
import sys

HELLO, REQUEST, SAMPLE, OUTPUTS, ERROR, BYE, METRIC = range(1, 8)

# The paper's arm (occam_kernels/robot/robot_parameters.hpp) and its load, (e13)-(e15).
m1, l1, d1, j1 = 10.0, 0.5, 0.25, 0.21
mL2, l2, dL2, jL2, M, I, g = 5.0, 0.4, 0.2, 0.067, 1.0, 0.001, 9.81
m2 = M + mL2
d2 = (mL2 * dL2 + M * l2) / m2
j2 = jL2 + I + M * (l2 - d2) ** 2 + mL2 * (d2 - dL2) ** 2
A = m1 * d1 * d1 + m2 * (l1 * l1 + d2 * d2) + j1 + j2
B = m2 * l1 * d2
H22 = m2 * d2 * d2 + j2


def acceleration(q, qd, tau):
    """H(q) qdd = tau - C(q, qd) qd - g(q), solved for qdd."""
    c2, s2 = math.cos(q[1]), math.sin(q[1])
    h11, h12 = A + 2 * B * c2, H22 + B * c2
    grav2 = m2 * d2 * g * math.cos(q[0] + q[1])
    bias1 = -B * s2 * (2 * qd[0] * qd[1] + qd[1] ** 2) + (m1 * d1 + m2 * l1) * g * math.cos(q[0]) + grav2
    bias2 = B * s2 * qd[0] ** 2 + grav2
    r1, r2 = tau[0] - bias1, tau[1] - bias2
    det = h11 * H22 - h12 * h12
    return [(H22 * r1 - h12 * r2) / det, (h11 * r2 - h12 * r1) / det]


def desired(t):
    """The controller's sine: centre + amplitude sin(2 pi f t), per joint, and its derivatives."""
    out = []
    for c, a, f in ((0.3, 0.5, 0.5), (0.6, 0.4, 0.8)):
        w = 2 * math.pi * f
        out.append((c + a * math.sin(w * t), a * w * math.cos(w * t), -a * w * w * math.sin(w * t)))
    return out


class Arm:
    def __init__(self):
        self.q, self.qd, self.tau, self.t, self.worst = [0.3, 0.6], [0.0, 0.0], [0.0, 0.0], 0.0, 0.0

    def step(self, h):
        q, v, tau = self.q, self.qd, self.tau
        k1v = acceleration(q, v, tau)
        q2 = [q[i] + h / 2 * v[i] for i in range(2)]; v2 = [v[i] + h / 2 * k1v[i] for i in range(2)]
        k2v = acceleration(q2, v2, tau)
        q3 = [q[i] + h / 2 * v2[i] for i in range(2)]; v3 = [v[i] + h / 2 * k2v[i] for i in range(2)]
        k3v = acceleration(q3, v3, tau)
        q4 = [q[i] + h * v3[i] for i in range(2)]; v4 = [v[i] + h * k3v[i] for i in range(2)]
        k4v = acceleration(q4, v4, tau)
        self.q = [q[i] + h / 6 * (v[i] + 2 * v2[i] + 2 * v3[i] + v4[i]) for i in range(2)]
        self.qd = [v[i] + h / 6 * (k1v[i] + 2 * k2v[i] + 2 * k3v[i] + k4v[i]) for i in range(2)]
        self.t += h

    def advance_to(self, t, step=1e-4):
        while self.t < t - 1e-15:
            self.step(min(step, t - self.t))
        want = desired(self.t)
        self.worst = max(self.worst, *(abs(self.q[i] - want[i][0]) for i in range(2)))


def frame(kind, body):
    return struct.pack("<IB", len(body) + 1, kind) + body


def receive(sock):
    def exactly(n):
        data = b""
        while len(data) < n:
            chunk = sock.recv(n - len(data))
            if not chunk:
                raise ConnectionError("the emulator closed the connection")
            data += chunk
        return data
    (length,) = struct.unpack("<I", exactly(4))
    body = exactly(length)
    return body[0], body[1:]


def main(host, port):
    arm = Arm()
    with socket.create_connection((host, port), timeout=10) as sock:
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        kind, body = receive(sock)  # the emulator's hello
        if kind != HELLO:
            sys.exit("the emulator's first frame is not its hello")
        version, _role, precision, period_ns, joints, n_sample, n_out, n = struct.unpack_from("<HBBIHHHB", body)
        robot = body[15:15 + n].decode()
        if robot not in ("paper", "paper-2dof") or (n_sample, n_out) != (8, 2):
            sys.exit(f"this plant is the paper's arm (8 sample values, 2 torques); the emulator runs {robot}")
        name = robot.encode()
        sock.sendall(frame(HELLO, struct.pack("<HBBIHHHB", version, 1, precision, period_ns, joints, n_sample, n_out, len(name)) + name))
        samples = 0
        while True:
            kind, body = receive(sock)
            if kind == REQUEST:
                period, at_ps = struct.unpack("<Qq", body)
                arm.advance_to(at_ps * 1e-12)
                want = desired(arm.t)
                values = arm.q + [want[0][0], want[1][0], want[0][1], want[1][1], want[0][2], want[1][2]]
                sock.sendall(frame(SAMPLE, struct.pack("<QH8d", period, 8, *values)))
                samples += 1
            elif kind == OUTPUTS:
                period, at_ps, count = struct.unpack_from("<QqH", body)
                arm.advance_to(at_ps * 1e-12)
                arm.tau = list(struct.unpack_from(f"<{count}d", body, 18))
            elif kind == BYE:
                key, label, unit = b"python.worst_error_rad", b"tracking (Python plant): worst |q - q_d|", b"rad"
                sock.sendall(frame(METRIC, bytes([len(key)]) + key + bytes([len(label)]) + label + bytes([len(unit)]) + unit
                                   + struct.pack("<Bd", 6, arm.worst)))
                sock.sendall(frame(BYE, struct.pack("<Q", samples)))
                print(f"{samples} samples; worst tracking error {arm.worst:.6f} rad")
                return
            elif kind == ERROR:
                code, n = struct.unpack_from("<HH", body)
                sys.exit(f"the emulator stopped the run (code {code}): {body[4:4 + n].decode()}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "127.0.0.1", int(sys.argv[2]) if len(sys.argv) > 2 else 5000)
