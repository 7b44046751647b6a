"""One spring's force: the handout's force(p0, p1), plus its damper. Everything else sums these."""

import taichi as ti

FORCE, STIFF, MATVEC = 0, 1, 2  # which per-spring term a sum over a knot's springs gathers


@ti.func
def spring(d, dv, k, rest, c, damped: ti.template(), axial: ti.template()):
    """Force on p1 from the spring p0-p1; d = p1 - p0, dv = v1 - v0.

    Hooke: fs = -k (l - rest) along e = d / l. l = 0 (two knots on top of each other) has no direction:
    the force is then zero instead of NaN.
    """
    inv = ti.rsqrt(ti.max(d.dot(d), 1e-30))  # one reciprocal square root: length and direction from it
    e = d * inv
    length = d.dot(d) * inv
    f = -k * (length - rest) * e
    if ti.static(damped):
        if ti.static(axial):
            f -= c * dv.dot(e) * e  # dashpot along the spring only
        else:
            f -= c * dv  # the handout's damper on the full relative velocity
    return f


@ti.func
def stiffness_times(d, rest, k, w):
    """S·w, S = -∂f/∂x of one spring (d = p1 - p0), with the transverse part clamped at zero when compressed
    so that the implicit step's matrix stays positive definite (the usual Baraff–Witkin practice)."""
    length = d.norm()
    e = d / ti.max(length, 1e-30)
    along = e.dot(w) * e
    transverse = ti.max(0.0, 1.0 - rest / ti.max(length, 1e-30))
    return k * (along + transverse * (w - along))


@ti.func
def damping_times(d, c, w, axial: ti.template()):
    """C·w, C = -∂f/∂v of one damper: c·I (relative) or c·e·eᵀ (axial)."""
    out = c * w
    if ti.static(axial):
        e = d / ti.max(d.norm(), 1e-30)
        out = c * e.dot(w) * e
    return out


@ti.func
def sphere_contact(x, v, ball, friction: ti.template()):
    """A knot inside the sphere ball = (cx, cy, cz, r, μ) goes back to its surface and loses its inward velocity;
    with friction, Coulomb's law at the velocity level: the tangential speed drops by μ times the inward speed
    removed (the normal impulse), and stops when that is more (static friction)."""
    centre = ti.Vector([ball[0], ball[1], ball[2]])
    off = x - centre
    dist = off.norm()
    xn, vn = x, v
    if dist < ball[3]:
        n = off / ti.max(dist, 1e-12)
        xn = centre + ball[3] * n
        inward = ti.min(v.dot(n), 0.0)
        vn = v - inward * n
        if ti.static(friction):
            normal = vn.dot(n) * n
            tangent = vn - normal
            keep = ti.max(0.0, 1.0 + ball[4] * inward / ti.max(tangent.norm(), 1e-12))
            vn = normal + keep * tangent
    return xn, vn


@ti.func
def spring_lanes(d: ti.template(), dv: ti.template(), ok, k, rest, c, damped: ti.template(), axial: ti.template()):
    """spring() for L knots at once: d, dv are [x, y, z] lists of L-lane vectors (one lane per knot), and so
    is the result; lanes where ok is false get no force. Along-the-spring terms are gathered into one
    coefficient of d (fewer operations per lane); the sums agree with spring() to rounding (tests/test_lanes.py)."""
    dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
    inv = ti.rsqrt(ti.max(dd, 1e-30))
    along = -k * (dd * inv - rest)  # Hooke: -k (l - rest), along e = d / l
    if ti.static(damped and axial):
        along -= c * (dv[0] * d[0] + dv[1] * d[1] + dv[2] * d[2]) * inv  # the dashpot: -c (dv·e)
    coef = ti.select(ok, along * inv, 0.0)
    f = [coef * d[0], coef * d[1], coef * d[2]]
    if ti.static(damped and not axial):
        for a in ti.static(range(3)):
            f[a] -= ti.select(ok, c * dv[a], 0.0)  # the handout's damper on the full relative velocity
    return f


@ti.func
def sphere_contact_lanes(x: ti.template(), v: ti.template(), ball, friction: ti.template()):
    """sphere_contact() for L knots at once ([x, y, z] lists of L-lane vectors), masked instead of branched."""
    off = [x[0] - ball[0], x[1] - ball[1], x[2] - ball[2]]
    dist = ti.sqrt(off[0] * off[0] + off[1] * off[1] + off[2] * off[2])
    inside = dist < ball[3]
    n = [off[a] / ti.max(dist, 1e-12) for a in ti.static(range(3))]
    inward = ti.min(v[0] * n[0] + v[1] * n[1] + v[2] * n[2], 0.0)
    xn = [ti.select(inside, ball[a] + ball[3] * n[a], x[a]) for a in ti.static(range(3))]
    vc = [v[a] - inward * n[a] for a in ti.static(range(3))]
    if ti.static(friction):
        along = vc[0] * n[0] + vc[1] * n[1] + vc[2] * n[2]
        t = [vc[a] - along * n[a] for a in ti.static(range(3))]
        speed = ti.sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2])
        keep = ti.max(0.0, 1.0 + ball[4] * inward / ti.max(speed, 1e-12))
        for a in ti.static(range(3)):
            vc[a] = along * n[a] + keep * t[a]
    vn = [ti.select(inside, vc[a], v[a]) for a in ti.static(range(3))]
    return xn, vn
