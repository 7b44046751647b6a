"""Task 8, reference solution: the net behaves like cloth with structural, shear and bending springs."""

import math

import taichi as ti

dt = 1.0 / 60.0
NI, NJ = 10, 10  # knots along i (rows) and j (columns); knot (i, j) is position[i * NJ + j]
h = 1.0  # spacing
k = 300.0
c = 5.0
m = 1.0
g = (0.0, -9.8, 0.0)

# (di, dj, rest length): each knot's neighbours, in both directions
SPRINGS = (
    [(0, 1, h), (1, 0, h), (0, -1, h), (-1, 0, h)]  # structural
    + [(1, 1, math.sqrt(2) * h), (1, -1, math.sqrt(2) * h), (-1, 1, math.sqrt(2) * h), (-1, -1, math.sqrt(2) * h)]
    + [(0, 2, 2 * h), (2, 0, 2 * h), (0, -2, 2 * h), (-2, 0, 2 * h)]  # bending
)

acc = ti.Vector.field(3, float, shape=NI * NJ)


@ti.func
def force(p0, p1, v0, v1, rest):
    """Force on p1 from the spring and damper between p0 and p1."""
    d = p1 - p0
    l = d.norm()
    e = d / l if l > 0 else d * 0
    return -k * (l - rest) * e - c * (v1 - v0)


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    for i, j in ti.ndrange(NI, NJ):
        me = i * NJ + j
        f = ti.Vector([0.0, 0.0, 0.0])
        for s in ti.static(SPRINGS):
            ii, jj = i + s[0], j + s[1]
            if 0 <= ii < NI and 0 <= jj < NJ:
                other = ii * NJ + jj
                f += force(position[other], position[me], velocity[other], velocity[me], s[2])
        acc[me] = f / m + ti.Vector(g)
    for n in range(NI * NJ):
        if fixed[n] == 0:
            velocity[n] += acc[n] * dt
            position[n] += velocity[n] * dt
