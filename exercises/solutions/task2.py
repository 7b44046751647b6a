"""Task 2, reference solution: turn the star once per second with the precomputed matrix."""

import math

import taichi as ti

dt = 1.0 / 60.0
position = [(0.0, 80.0), (47.02, -64.72), (-76.08, 24.72), (76.08, 24.72), (-47.02, -64.72), (0.0, 80.0)]

# the matrix of one frame, computed once: t = 2π·dt
cos_t = math.cos(2.0 * math.pi * dt)
sin_t = math.sin(2.0 * math.pi * dt)


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    for i in position:
        if fixed[i] == 0:
            p = position[i]  # the previous state, read whole before either coordinate changes
            position[i] = ti.Vector([cos_t * p[0] + sin_t * p[1], -sin_t * p[0] + cos_t * p[1]])
