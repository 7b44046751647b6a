"""Task 7, reference solution: task 6 with the modified Euler method (Heun's trapezoid rule), as the handout
writes it: a evaluated once, at t."""

import taichi as ti

dt = 1.0 / 60.0
l0 = 30.0
k = 300.0
m = 1.0
g = (0.0, -980.0)
c = 5.0  # damper coefficient
position = [(0.0, 80.0), (47.02, -64.72), (-76.08, 24.72), (76.08, 24.72), (-47.02, -64.72), (0.0, 80.0)]

acc = ti.Vector.field(2, float, shape=len(position))


@ti.func
def force(p0, p1, v0, v1):
    """Force on p1 from the spring and damper between p0 and p1: f - c(v1 - v0)."""
    d = p1 - p0
    l = d.norm()
    e = d / l if l > 0 else d * 0
    return -k * (l - l0) * e - c * (v1 - v0)


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    n = position.shape[0]
    for i in range(n):  # all forces from the current state, before anything moves
        f = ti.Vector([0.0, 0.0])
        if i > 0:
            f += force(position[i - 1], position[i], velocity[i - 1], velocity[i])
        if i < n - 1:
            f += force(position[i + 1], position[i], velocity[i + 1], velocity[i])
        acc[i] = f / m + ti.Vector(g)
    for i in range(n):
        if fixed[i] == 0:
            v0 = velocity[i]  # v(t), kept for the average
            v1 = v0 + acc[i] * dt  # v(t + dt) = v(t) + a(t) dt
            position[i] += 0.5 * (v0 + v1) * dt  # p(t + dt) = p(t) + (v(t) + v(t + dt)) dt / 2
            velocity[i] = v1
