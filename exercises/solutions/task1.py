"""Task 1, reference solution: the star as one closed polyline of 6 points."""

import math

import taichi as ti

dt = 1.0 / 60.0


def _tip(n):
    angle = math.pi / 2 - n * 4 * math.pi / 5  # every second vertex of a pentagon: a pentagram
    return (round(80 * math.cos(angle), 2), round(80 * math.sin(angle), 2))


position = [_tip(n) for n in range(6)]  # the sixth point closes the star


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    pass  # task 1 only draws
