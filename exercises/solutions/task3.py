"""Task 3, reference solution: one spring between p0 and p1; p0 fixed, only p1 moves."""

import taichi as ti

dt = 1.0 / 60.0
l0 = 30.0  # rest length
k = 300.0  # stiffness
m = 1.0  # mass
position = [(0.0, 80.0), (47.02, -64.72), (-76.08, 24.72), (76.08, 24.72), (-47.02, -64.72), (0.0, 80.0)]


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    d = position[1] - position[0]  # (dx, dy)
    l = d.norm()  # spring length
    x = l - l0  # stretch
    fs = -k * x  # Hooke's law
    e = d / l if l > 0 else d * 0  # direction of the spring (none when p0 and p1 meet)
    f = fs * e
    a = f / m
    if fixed[1] == 0:
        velocity[1] = velocity[1] + a * dt  # v = v1 + a·dt
        position[1] = position[1] + velocity[1] * dt  # p = p1 + v·dt, with the new v
