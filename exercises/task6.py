"""Task 6 (課題6): the damper. Each spring also carries a damper on the relative velocity: the force on p1
用語 (terms): ダンパー damper, 減衰係数 c (damper coefficient), 相対速度 relative velocity v1 − v0, 重力 g
becomes f − c·(v1 − v0), with c = 5 (and the opposite on p0). Keep gravity.

An interior point i feels the sum of its two springs, f(Pi, Pi−1) + f(Pi, Pi+1); position[0] feels only the spring
to position[1], and the last point only the one to the point before it. Compute EVERY force first, then move
the points: a point moved before its neighbour's force is computed gives the neighbour a wrong force.
Right click toggles a point fixed (blue) / free (red): fixed[i] != 0 means the point does not move.

Run:   biyon demo --task 6 --solution exercises/task6.py        Check:   biyon check 6 exercises/task6.py
"""

import taichi as ti

dt = 1.0 / 60.0  # time per frame (s)
l0 = 30.0  # rest length
k = 300.0  # spring constant
m = 1.0  # mass of each point
g = (0.0, -980.0)  # gravity: use ti.Vector(g) inside a kernel
c = 5.0  # damper coefficient

position = [(0.0, 80.0), (47.02, -64.72), (-76.08, 24.72), (76.08, 24.72), (-47.02, -64.72), (0.0, 80.0)]

acc = ti.Vector.field(2, float, shape=len(position))  # room for every point's acceleration


@ti.func
def force(p0, p1, v0, v1):
    """The force on p1 from the spring and damper between p0 and p1 (positions p, velocities v)."""
    f = ti.Vector([0.0, 0.0])
    # TODO: the spring force of task 4, minus c·(v1 − v0)
    return f


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    n = position.shape[0]
    for i in range(n):
        pass  # TODO: acc[i] = (the sum of the forces on point i) / m + g
    for i in range(n):
        pass  # TODO: if point i is free: velocity[i] += acc[i]·dt, then position[i] += velocity[i]·dt
