"""Task 3 (課題3): one spring between p0 = position[0] and p1 = position[1].
用語 (terms): ばね spring, 自然長 l0 (rest length), ばね定数 k (spring constant), 質量 m (mass), 加速度 a,
速度 v (velocity), 位置 p (position), 時間刻み dt (time step), 固定点 fixed point

The star's points stay (and are drawn), but only p0 and p1 take part: p0 is fixed, only p1 moves.
    l = |p1 − p0|        length of the spring
    x = l − l0           how far it is stretched
    fs = −k·x            Hooke's law
    e = (p1 − p0) / l    its direction (a 2D vector)
    f = fs·e,  a = f / m
    v = v1 + a·dt        new velocity of p1 (v1 = velocity[1], 0 at the start)
    p = p1 + v·dt        new position of p1, with the new v
then store v in velocity[1] and p in position[1].

Run:   biyon demo --task 3 --solution exercises/task3.py        Check:   biyon check 3 exercises/task3.py
"""

import taichi as ti

dt = 1.0 / 60.0  # time per frame (s)
l0 = 30.0  # rest length of the spring
k = 300.0  # spring constant
m = 1.0  # mass of each point

position = [(0.0, 80.0), (47.02, -64.72), (-76.08, 24.72), (76.08, 24.72), (-47.02, -64.72), (0.0, 80.0)]


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    """position[i], velocity[i]: 2D vectors; fixed[i] != 0 while point i is fixed (blue) or dragged."""
    d = position[1] - position[0]  # (dx, dy)
    # TODO: l, x, fs, e, f, a; then, if p1 is not fixed, its new velocity and position
