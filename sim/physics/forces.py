"""One spring's force: the handout's force(p0, p1), plus its damper. Everything else sums these."""

import taichi as ti

FORCE, STIFF, MATVEC, DAMP = 0, 1, 2, 3  # which per-spring term a sum over a knot's springs gathers


@ti.func
def dot(p: ti.template(), q: ti.template()):
    total = p[0] * q[0]
    for a in ti.static(range(1, len(p))):
        total += p[a] * q[a]
    return total


@ti.func
def spring(d: ti.template(), dv: ti.template(), ok, k, rest, c, damped: ti.template(), axial: ti.template()):
    """Force on p1 from the spring p0-p1 and its damper; d = p1 - p0, dv = v1 - v0, as lists of components (scalars
    for one knot, or L-lane vectors for L knots at once: sim/step/lanes.py); where ok is 0 the force is zero.

    Hooke: fs = -k (l - rest) along e = d / l, gathered into one coefficient of d (one reciprocal square root gives
    both l and e). l = 0 (two knots on top of each other) has no direction: the force is then zero, not NaN."""
    dd = dot(d, d)
    inv = ti.rsqrt(ti.max(dd, 1e-30))
    along = -k * (dd * inv - rest)  # Hooke: -k (l - rest), along e = d / l
    if ti.static(damped and axial):
        along -= c * dot(dv, d) * inv  # the dashpot along the spring only: -c (dv·e)
    coef = ti.select(ok, along * inv, 0.0)
    f = [coef * d[a] for a in ti.static(range(len(d)))]
    if ti.static(damped and not axial):
        for a in ti.static(range(len(d))):
            f[a] -= ti.select(ok, c * dv[a], 0.0)  # the handout's damper on the full relative velocity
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
def sphere_contact(x: ti.template(), v: ti.template(), ball, friction: ti.template()):
    """A knot inside the sphere ball = (cx, cy, cz, r, μ) goes back to its surface and loses its inward velocity;
    with friction, Coulomb's law at the velocity level: the tangential speed drops by μ times the inward speed
    removed (the normal impulse), and stops when that is more (static friction). x, v: lists of components,
    scalars or lane vectors (masked, not branched, so that lanes vectorise)."""
    off = [x[a] - ball[a] for a in ti.static(range(3))]
    dist = ti.sqrt(dot(off, off))
    inside = dist < ball[3]
    n = [off[a] / ti.max(dist, 1e-12) for a in ti.static(range(3))]
    inward = ti.min(dot(v, n), 0.0)
    xn = [ti.select(inside, ball[a] + ball[3] * n[a], x[a]) for a in ti.static(range(3))]
    vc = [v[a] - inward * n[a] for a in ti.static(range(3))]
    if ti.static(friction):
        along = dot(vc, n)
        t = [vc[a] - along * n[a] for a in ti.static(range(3))]
        keep = ti.max(0.0, 1.0 + ball[4] * inward / ti.max(ti.sqrt(dot(t, t)), 1e-12))
        for a in ti.static(range(3)):
            vc[a] = along * n[a] + keep * t[a]
    vn = [ti.select(inside, vc[a], v[a]) for a in ti.static(range(3))]
    return xn, vn
