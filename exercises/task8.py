"""Task 8 (課題8): the net. Make it behave like cloth.
用語 (terms): 網 net, 布 cloth, 質点 knot, 構造ばね structural spring (h), せん断ばね shear spring (√2·h),
曲げばね bending spring (2·h), ダンパー damper, 重力 gravity

A 10×10 net of knots in 3D, spacing h = 1, the four corners fixed; knot (i, j) is position[i * NJ + j] (rows i, columns
j). It starts flat at y = 5. Cloth needs springs
    along rows and columns to the next knot (structural, rest length h),
    along both diagonals (shear, rest length √2·h),
    to the second knot along rows and columns (bending, rest length 2·h),
each with the damper of task 6. The handout gives no constants here: k = 300, c = 5, m = 1, g = (0, −9.8, 0).

Run:   biyon demo --task 8 --solution exercises/task8.py        Check:   biyon check 8 exercises/task8.py
Right drag turns the net; left drag moves a knot.
"""

import taichi as ti

dt = 1.0 / 60.0  # time per frame (s)
NI, NJ = 10, 10  # knots along i and j
h = 1.0  # spacing
k = 300.0  # spring constant
c = 5.0  # damper coefficient
m = 1.0  # mass of each knot
g = (0.0, -9.8, 0.0)  # gravity

acc = ti.Vector.field(3, float, shape=NI * NJ)


@ti.func
def force(p0, p1, v0, v1, rest):
    """The force on p1 from the spring (rest length `rest`) and damper between p0 and p1."""
    f = ti.Vector([0.0, 0.0, 0.0])
    # TODO: as in task 6, with this spring's rest length
    return f


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    for i, j in ti.ndrange(NI, NJ):
        pass  # TODO: acc[i * NJ + j] = (the sum of the forces from every neighbour (i + di, j + dj)) / m + g
    for n in range(NI * NJ):
        pass  # TODO: move the free knots
