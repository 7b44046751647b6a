"""Task 5 (課題5): gravity. The chain of task 4, and each point's acceleration is a = f/m + g.
用語 (terms): 重力 gravity g, 重力加速度 gravitational acceleration, 加速度 a = f/m + g, 質量 m (mass)

An interior point i feels the sum of its two springs, f(Pi, Pi−1) + f(Pi, Pi+1); position[0] feels only the spring
to position[1], and the last point only the one to the point before it. Compute EVERY force first, then move
the points: a point moved before its neighbour's force is computed gives the neighbour a wrong force.
Right click toggles a point fixed (blue) / free (red): fixed[i] != 0 means the point does not move.

Run:   biyon demo --task 5 --solution exercises/task5.py        Check:   biyon check 5 exercises/task5.py
"""

import taichi as ti

dt = 1.0 / 60.0  # time per frame (s)
l0 = 30.0  # rest length
k = 300.0  # spring constant
m = 1.0  # mass of each point
g = (0.0, -980.0)  # gravity: use ti.Vector(g) inside a kernel

position = [(0.0, 80.0), (47.02, -64.72), (-76.08, 24.72), (76.08, 24.72), (-47.02, -64.72), (0.0, 80.0)]

acc = ti.Vector.field(2, float, shape=len(position))  # room for every point's acceleration


@ti.func
def force(p0, p1):
    """The force on p1 from the spring between p0 and p1 (2D vectors)."""
    f = ti.Vector([0.0, 0.0])
    # TODO: l = |p1 − p0|, fs = −k·(l − l0), e = (p1 − p0)/l, f = fs·e
    return f


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    n = position.shape[0]
    for i in range(n):
        pass  # TODO: acc[i] = (the sum of the forces on point i) / m + g
    for i in range(n):
        pass  # TODO: if point i is free: velocity[i] += acc[i]·dt, then position[i] += velocity[i]·dt
