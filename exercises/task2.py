"""Task 2 (課題2): turn the star once per second.
用語 (terms): 回転 rotation, 回転行列 rotation matrix, 時間刻み dt (time step), 時計回り clockwise

update() is called once per frame, dt = 1/60 s after the previous one: compute the next state from the previous
one. One turn per second means turning by t = 2π·dt each frame with the matrix
    x' =  cos(t)·x + sin(t)·y
    y' = -sin(t)·x + cos(t)·y
Compute cos(t) and sin(t) once, outside update() (the handout's tip).

Run:   biyon demo --task 2 --solution exercises/task2.py        Check:   biyon check 2 exercises/task2.py
"""

import math  # noqa: F401  (math.cos, math.sin, math.pi)

import taichi as ti

dt = 1.0 / 60.0  # time per frame (s)

# the star from task 1
position = [(0.0, 80.0), (47.02, -64.72), (-76.08, 24.72), (76.08, 24.72), (-47.02, -64.72), (0.0, 80.0)]

# TODO: the matrix of one frame, computed once


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    """position[i] is the point's (x, y) as a 2D vector; fixed[i] != 0 while the point is fixed or dragged."""
    for i in position:
        if fixed[i] == 0:
            pass  # TODO: position[i] = the turned point (read the old x and y before changing either)
