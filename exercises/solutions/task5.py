"""Task 5, reference solution: the chain with gravity, a = f/m + g."""

import taichi as ti

dt = 1.0 / 60.0
l0 = 30.0
k = 300.0
m = 1.0
g = (0.0, -980.0)  # gravity
position = [(0.0, 80.0), (47.02, -64.72), (-76.08, 24.72), (76.08, 24.72), (-47.02, -64.72), (0.0, 80.0)]

acc = ti.Vector.field(2, float, shape=len(position))  # every acceleration first, then every move


@ti.func
def force(p0, p1):
    """Force on p1 from the spring between p0 and p1."""
    d = p1 - p0
    l = d.norm()
    e = d / l if l > 0 else d * 0  # no direction when the two points meet: no force, not NaN
    return -k * (l - l0) * e


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    n = position.shape[0]
    for i in range(n):  # 1) all forces from the current positions
        f = ti.Vector([0.0, 0.0])
        if i > 0:
            f += force(position[i - 1], position[i])
        if i < n - 1:
            f += force(position[i + 1], position[i])
        acc[i] = f / m + ti.Vector(g)
    for i in range(n):  # 2) then every free point moves (fixed ones keep zero velocity)
        if fixed[i] == 0:
            velocity[i] += acc[i] * dt
            position[i] += velocity[i] * dt
