"""One spring's force: the handout's force(p0, p1), plus its damper. Everything else sums these."""

import taichi as ti


@ti.func
def spring(d, dv, k, rest, c, damped: ti.template(), axial: ti.template()):
    """Force on p1 from the spring p0-p1; d = p1 - p0, dv = v1 - v0.

    Hooke: fs = -k (l - rest) along e = d / l. l = 0 (two knots on top of each other) has no direction:
    the force is then zero instead of NaN.
    """
    length = d.norm()
    e = d / ti.max(length, 1e-30)
    f = -k * (length - rest) * e
    if ti.static(damped):
        if ti.static(axial):
            f -= c * dv.dot(e) * e  # dashpot along the spring only
        else:
            f -= c * dv  # the handout's damper on the full relative velocity
    return f
