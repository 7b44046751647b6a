"""What the checker asks of each task: the states it runs a submission from (probes) and the checks, in the
handout's order, each with a message in the handout's terms and a hint when the numbers match a known mistake.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from sim import build
from sim.settings import STAR
from sim.topology import springs as spring_list
from sim.topology import start_positions

from .forms import METHODS, Forces, Form, identify, one_step
from .sandbox import Probe

H = 1.0 / 60.0
MATCH = 1e-7  # one step agrees with a form (relative)
TRAJECTORY = 1e-6  # a whole trajectory agrees (relative)


@dataclass
class Check:
    name: str
    status: str  # pass | fail | error
    message: str
    task_id: int
    output: str = ""


@dataclass
class Ctx:
    task: int
    run: object
    probes: dict = field(default_factory=dict)
    out: list = field(default_factory=list)
    form: object = None
    form_err: float = math.inf
    forces: object = None
    expected: object = None  # the form one step should have

    def add(self, name, status, message):
        self.out.append(Check(name, status, message, self.task))
        return status == "pass"

    def traj(self, name):
        return self.run.results.get(name)

    def error(self, name):
        return self.run.errors.get(name)


def _rng():
    return np.random.default_rng(int.from_bytes(np.random.bytes(4), "little"))  # new states every check


def _fmt(p):
    return "(" + ", ".join(f"{c:.4g}" for c in p) + ")"


# ---- probes ---------------------------------------------------------------------------------------------


def probes_for(task):
    rng = _rng()
    star = np.array(STAR, float)
    zeros = np.zeros_like(star)
    if task == 1:
        return []
    if task == 2:
        return [Probe("star", star, zeros, np.zeros(6, int), 60)]
    fixed0 = np.array([1, 0, 0, 0, 0, 0])
    if task == 3:
        two = star.copy()
        two[0], two[1] = (0.0, 0.0), (0.0, 50.0)
        rand = two.copy()
        rand[1] += rng.uniform(-10, 10, 2)
        return [
            Probe("handout", two, zeros, fixed0, 60),
            Probe("random", rand, np.vstack([zeros[:1], rng.uniform(-50, 50, (1, 2)), zeros[2:]]), fixed0, 1),
        ]
    if task in (4, 5, 6, 7):
        rand = star + rng.normal(0, 5, star.shape)
        v = rng.normal(0, 20, star.shape)
        fixed = np.array([1, 0, 0, 1, 0, 0])
        v[fixed == 1] = 0.0
        meet = star.copy()
        meet[2] = meet[1]
        return [
            Probe("random", rand, v, fixed, 1),
            Probe("star", star, zeros, fixed0, 60),
            Probe("meet", meet, zeros, fixed0, 2),
        ]
    cfg = build("8")
    x = start_positions(cfg)
    fixed = np.zeros(len(x), int)
    fixed[list(cfg.fixed_indices)] = 1
    rand_fixed = fixed.copy()
    rand_fixed[45] = 1
    v = rng.normal(0, 0.5, x.shape)
    v[rand_fixed == 1] = 0.0
    meet = x.copy()
    meet[12] = meet[11]
    return [
        Probe("random", x + rng.normal(0, 0.1, x.shape), v, rand_fixed, 1),
        Probe("net", x, np.zeros_like(x), fixed, 30),
        Probe("meet", meet, np.zeros_like(x), fixed, 2),
    ]


def forces_for(task):
    """The handout's forces of the task (its answer key) as a NumPy model."""
    if task == 8:
        cfg = build("8")
        return Forces(spring_list(cfg), cfg.knots, cfg.k, cfg.c, cfg.m, cfg.g, "relative")
    links = 1 if task == 3 else 5
    pairs = np.array([(i, i + 1, 30.0) for i in range(links)])
    g = (0.0, -980.0) if task >= 5 else (0.0, 0.0)
    return Forces(pairs, 6, 300.0, 5.0 if task >= 6 else 0.0, 1.0, g, "relative" if task >= 6 else None)


FORCE_MISTAKES = {
    3: ["wrong-sign"],
    4: ["wrong-sign", "ends-no-force", "ends-gravity-only"],
    5: ["wrong-sign", "ends-no-force", "ends-gravity-only", "no-gravity", "gravity-up"],
    6: ["wrong-sign", "ends-no-force", "ends-gravity-only", "no-gravity", "gravity-up", "no-damper", "absolute-damper"],
    8: [
        "wrong-sign",
        "shear-rest-h",
        "no-bending",
        "no-shear",
        "structural-only",
        "no-damper",
        "axial-damper",
        "no-gravity",
    ],
}
FORCE_MISTAKES[7] = FORCE_MISTAKES[6]

HINT = {
    "wrong-sign": "the spring force has the wrong sign: fs = −k·x pulls the points together when the spring is "
    "stretched (x = l − l0 > 0)",
    "ends-no-force": "the end points feel no spring: position[0] feels the spring to position[1], and "
    "position[points − 1] the one to position[points − 2]",
    "ends-gravity-only": "the end points feel no spring: position[0] feels the spring to position[1], and "
    "position[points − 1] the one to position[points − 2]",
    "no-gravity": "gravity is missing: a = f/m + g with g = (0, −980)",
    "gravity-up": "gravity points up: g = (0, −980)",
    "no-damper": "the damper is missing: the force on p1 is f − c·(v1 − v0) with c = 5",
    "absolute-damper": "the damper acts on the absolute velocity (−c·v1); the handout's damper acts on the "
    "relative velocity: f − c·(v1 − v0)",
    "axial-damper": "",
    "shear-rest-h": "the diagonal (shear) springs have the structural rest length h; a diagonal is √2·h long",
    "no-bending": "the bending springs are missing: springs to the second neighbour along rows and columns, "
    "rest length 2·h",
    "no-shear": "the shear springs are missing: springs along both diagonals, rest length √2·h",
    "structural-only": "only structural springs: cloth also needs shear (diagonals, √2·h) and bending (second "
    "neighbours, 2·h) springs",
    "moved-in-loop": "points are moved inside the force loop, so later points feel forces from already-moved "
    "ones: compute every force first, then move every point (two loops)",
}

METHOD_NOTE = {
    "semi-implicit-euler": "semi-implicit Euler: v = v1 + a·dt, then p = p1 + v·dt with the new v (the handout's code)",
    "explicit-euler": "that is forward (explicit) Euler: p uses v(t), not the new v; the handout's code uses the new "
    "v (semi-implicit Euler), which is stable here while forward Euler is not. Accepted.",
    "heun-seed": "the handout's modified Euler (Heun) with a evaluated once, at t",
    "heun": "that is the true two-stage Heun (a second force evaluation at the predicted state): second order, "
    "more accurate than the handout's form. Accepted.",
    "midpoint": "that is the true two-stage midpoint method: second order, more accurate than the handout's form. "
    "Accepted.",
    "rk4": "that is fourth-order Runge–Kutta: far more accurate than asked. Accepted.",
}


def forms_for(task):
    mistakes = FORCE_MISTAKES.get(task, [])
    forms = [Form(f, m) for f in ["handout", *mistakes] for m in METHODS]
    return forms + [Form("handout", "moved-in-loop")]


# ---- the checks -----------------------------------------------------------------------------------------


def not_done(ctx, probe, what):
    """True (and a failing check) when the submission's update leaves every knot where it was."""
    tr = ctx.traj(probe)
    if tr is None:
        return False
    x, _ = tr
    if len(x) > 1 and np.array_equal(x[1], x[0]):
        ctx.add(what, "fail", "not done yet: nothing moved in one frame; fill in update() (see the TODOs)")
        return True
    return False


def probe_missing(ctx, probe, name):
    """An error check when the probe did not run or raised; True if so."""
    err = ctx.error(probe)
    if err:
        ctx.add(name, "error", f"update() raised an error: {err}")
        return True
    if ctx.traj(probe) is None:
        ctx.add(name, "error", "update() gave no usable positions (wrong field shapes or types?)")
        return True
    return False


def check_task1(ctx):
    pos = ctx.run.module.get("position")
    name = "the star is one closed polyline of 6 points"
    try:
        pts = np.asarray(pos, float)
    except (TypeError, ValueError):
        pts = None
    if pts is None or pts.ndim != 2 or pts.shape[1] != 2:
        ctx.add(name, "fail", "position must be a list of (x, y) points")
        return
    if pts.shape[0] == 2 and np.allclose(pts, [[0, 0], [0, 50]]):
        ctx.add(
            name,
            "fail",
            "not done yet: position still holds the handout's two starting points; put the star's 6 points there",
        )
        return
    if pts.shape[0] != 6 or not np.allclose(pts[0], pts[5], atol=0.01):
        ctx.add(
            name,
            "fail",
            f"expected 6 points with the last equal to the first; found {pts.shape[0]} points, "
            f"first {_fmt(pts[0])}, last {_fmt(pts[-1])}",
        )
        return
    ctx.add(name, "pass", "6 points, the last closes the polyline")
    five = pts[:5]
    centre = five.mean(axis=0)
    radii = np.linalg.norm(five - centre, axis=1)
    angles = np.degrees(np.arctan2(*(five - centre).T[::-1]))
    steps = (np.diff(np.append(angles, angles[0])) + 360) % 360
    name = "the five points form a regular pentagram"
    if radii.min() <= 0 or radii.max() - radii.min() > 0.01 * radii.mean():
        ctx.add(name, "fail", f"the points are not on one circle around their centre: radii {radii.round(2)}")
    elif np.allclose(steps, 144, atol=1) or np.allclose(steps, 216, atol=1):
        ctx.add(name, "pass", "each line joins every second vertex of a regular pentagon")
    elif np.allclose(steps, 72, atol=1) or np.allclose(steps, 288, atol=1):
        ctx.add(name, "fail", "that is a pentagon: a star joins every second vertex (steps of 144°)")
    else:
        ctx.add(name, "fail", f"the turns between points should all be 144°; found {steps.round(1)}°")
    name = "radius 80, centred on the origin, top at (0, 80) (the handout's picture)"
    top = five[np.argmax(five[:, 1])]
    if abs(radii.mean() - 80) < 0.5 and np.abs(centre).max() < 0.5 and np.abs(top - [0, 80]).max() < 0.5:
        ctx.add(name, "pass", "as in the handout's screenshot")
    else:
        ctx.add(
            name,
            "fail",
            f"the handout's star has radius 80 centred on the origin with its top at (0, 80); "
            f"yours has radius {radii.mean():.4g} centred at {_fmt(centre)}, top {_fmt(top)}",
        )


def _rotation(points, angle, in_place=False):
    c, s = math.cos(angle), math.sin(angle)
    x, y = points[:, 0], points[:, 1]
    xn = c * x + s * y
    yn = -s * (xn if in_place else x) + c * y
    return np.stack([xn, yn], axis=1)


def check_task2(ctx):
    if probe_missing(ctx, "star", "the star moves") or not_done(ctx, "star", "the star moves"):
        return
    x, _ = ctx.traj("star")
    ctx.add("the star moves", "pass", "it turns")
    theta = 2 * math.pi * H
    name = "one frame is the handout's matrix x' = cos(2π·dt)x + sin(2π·dt)y, y' = −sin(2π·dt)x + cos(2π·dt)y"
    ccw = "it turns counter-clockwise: the handout's matrix turns clockwise (+sin·y in x', −sin·x in y')"
    candidates = {
        "right": _rotation(x[0], theta),
        "in place: y' was computed from the already-updated x' (so the star shrinks); keep the old x": _rotation(
            x[0], theta, in_place=True
        ),
        ccw: _rotation(x[0], -theta),
        "the angle is in degrees: ti.cos and ti.sin take radians, 2π·dt per frame": _rotation(x[0], 360 * H),
        "the angle was converted to degrees: 2π·dt is already in radians": _rotation(x[0], math.radians(theta)),
        "in place and counter-clockwise: keep the old x for y', and turn clockwise": _rotation(
            x[0], -theta, in_place=True
        ),
    }
    errs = {k: np.abs(v - x[1]).max() for k, v in candidates.items()}
    best = min(errs, key=errs.get)
    if errs[best] > 1e-6 * 80:
        ctx.add(
            name, "fail", f"after one frame point 0 should be at {_fmt(candidates['right'][0])}; found {_fmt(x[1][0])}"
        )
    elif best == "right":
        ctx.add(name, "pass", "the precomputed matrix, applied to the previous state")
    else:
        ctx.add(name, "fail", best)
    r0, r60 = np.linalg.norm(x[0], axis=1), np.linalg.norm(x[-1], axis=1)
    name = "the star keeps its size"
    if np.abs(r60 - r0).max() < 1e-6 * 80:
        ctx.add(name, "pass", "every point keeps its distance from the origin")
    else:
        ctx.add(
            name,
            "fail",
            f"the top point's distance from the origin went from {r0[0]:.4g} to {r60[0]:.4g} "
            "in 60 frames (computing y' from the already-updated x shrinks the star)",
        )
    name = "one turn per second: back at the start after 60 frames"
    off = np.abs(x[-1] - x[0]).max()
    if off < 1e-6 * 80:
        ctx.add(name, "pass", "every point is back after 60 frames (1 s)")
    else:
        turned = math.degrees(math.atan2(x[-1][0][0], x[-1][0][1]) - math.atan2(x[0][0][0], x[0][0][1]))
        ctx.add(
            name,
            "fail",
            f"after 60 frames (1 s) the star should be back at its start; "
            f"point 0 is off by {off:.4g} (turned {turned % 360:.3g}°)",
        )


def _identify(ctx, probe):
    x, v = ctx.traj(probe)
    p = ctx.probes[probe]
    pinned = p.fixed.astype(bool)
    free_v = v[1].copy()
    free_v[pinned] = 0.0  # fixed knots' velocity is checked on its own
    ctx.forces = forces_for(ctx.task)
    ctx.form, ctx.form_err = identify(ctx.forces, forms_for(ctx.task), p.x0, p.v0, x[1], free_v, H, pinned)
    return ctx.form_err <= MATCH


def _expected(ctx, probe):
    p = ctx.probes[probe]
    method = "heun-seed" if ctx.task == 7 else "semi-implicit-euler"
    return one_step(ctx.forces, Form("handout", method), p.x0, p.v0, H, p.fixed.astype(bool))


def check_chain(ctx):
    """Tasks 3–8: one step from a random state names the form; then fixed knots, a trajectory, l = 0."""
    net = ctx.task == 8
    what = "the net moves" if net else ("p1 moves" if ctx.task == 3 else "the chain moves")
    if probe_missing(ctx, "random", what) or not_done(ctx, "random", what):
        return
    ctx.add(what, "pass", "the update moves the knots")
    matched = _identify(ctx, "random")
    x, v = ctx.traj("random")
    p = ctx.probes["random"]
    if ctx.task == 3:
        still = [0, 2, 3, 4, 5]
        moved = np.abs(x[:, still] - p.x0[still]).max()
        ctx.add(
            "p0 and the other four points stay where they are",
            "pass" if moved == 0 else "fail",
            "only p1 moves"
            if moved == 0
            else f"points other than p1 moved by up to {moved:.4g}; in task 3 only p1 = position[1] moves",
        )
    force, method = (ctx.form.force, ctx.form.method) if matched else (None, None)
    if not matched:
        xe, _ = _expected(ctx, "random")
        i = int(np.argmax(np.abs(xe - x[1]).max(axis=1)))
        nomatch = (
            f"one frame from a random state does not match the handout's formulas: knot {i} should be at "
            f"{_fmt(xe[i])}, found {_fmt(x[1][i])}"
        )

    def verdict(name, bad, ok_text, extra_note=""):
        if not matched:
            ctx.add(name, "fail", nomatch)
        elif force in bad:
            ctx.add(name, "fail", HINT[force])
        else:
            ctx.add(name, "pass", ok_text + extra_note)

    if net:
        verdict("structural springs (rest length h)", ["wrong-sign"], "rows and columns")
        verdict(
            "shear springs (both diagonals, rest length √2·h)",
            ["no-shear", "structural-only", "shear-rest-h"],
            "both diagonals",
        )
        verdict(
            "bending springs (second neighbours, rest length 2·h)",
            ["no-bending", "structural-only"],
            "second neighbours along rows and columns",
        )
        note = " (an axial dashpot, projected on each spring: accepted)" if force == "axial-damper" else ""
        verdict("gravity and the damper", ["no-gravity", "no-damper"], "g = (0, −9.8, 0), c = 5", note)
    else:
        verdict("the spring force fs = −k·(l − l0) along e = (p1 − p0)/l", ["wrong-sign"], "Hooke's law")
        if ctx.task >= 4:
            verdict(
                "every segment is a spring; the ends feel one",
                ["ends-no-force", "ends-gravity-only"],
                "interior points feel two springs, the ends one",
            )
        if ctx.task >= 5:
            verdict("gravity: a = f/m + g", ["no-gravity", "gravity-up"], "g = (0, −980)")
        if ctx.task >= 6:
            verdict("the damper on the relative velocity: f − c·(v1 − v0)", ["no-damper", "absolute-damper"], "c = 5")
    if ctx.task >= 4:
        name = "all forces before any point moves"
        if matched and method == "moved-in-loop":
            ctx.add(name, "fail", HINT["moved-in-loop"])
        else:
            ctx.add(name, "fail" if not matched else "pass", nomatch if not matched else "forces first, then moves")
    _check_method(ctx, matched, method, nomatch if not matched else "")
    _check_fixed(ctx)
    long_probe = {3: "handout", 8: "net"}.get(ctx.task, "star")
    _check_trajectory(ctx, long_probe, method if matched and method != "moved-in-loop" else None)
    if ctx.task >= 4:
        _check_meet(ctx)


def _check_method(ctx, matched, method, nomatch):
    if ctx.task == 7:
        name = "the modified Euler (Heun) step: p(t+dt) = p(t) + ½(v(t) + v(t+dt))·dt"
        if not matched:
            ctx.add(name, "fail", nomatch)
        elif method == "semi-implicit-euler":
            ctx.add(
                name,
                "fail",
                "that is semi-implicit Euler: v was overwritten before averaging; keep v(t) and "
                "average it with v(t + dt) = v(t) + a(t)·dt",
            )
        elif method == "explicit-euler":
            ctx.add(name, "fail", "that is forward Euler p += v(t)·dt; Heun averages v(t) and v(t + dt)")
        elif method == "moved-in-loop":
            ctx.add(name, "fail", HINT["moved-in-loop"])
        else:
            ctx.add(name, "pass", METHOD_NOTE[method])
        return
    name = "the update: v = v1 + a·dt, then p = p1 + v·dt" if ctx.task < 8 else "the time step"
    if not matched:
        ctx.add(name, "fail", nomatch)
    elif method == "moved-in-loop":
        ctx.add(name, "pass", "semi-implicit Euler (but see: all forces before any point moves)")
    else:
        ctx.add(name, "pass", METHOD_NOTE[method])


def _check_fixed(ctx):
    p = ctx.probes["random"]
    x, v = ctx.traj("random")
    pinned = p.fixed.astype(bool)
    name = "fixed points stay where they are, with zero velocity"
    moved = np.abs(x[:, pinned] - p.x0[pinned]).max()
    speed = np.abs(v[:, pinned]).max()
    if moved > 0:
        ctx.add(name, "fail", f"a fixed (blue) point moved by {moved:.4g}; fixed points do not move")
    elif speed > 0:
        ctx.add(
            name,
            "fail",
            "fixed points' velocity keeps integrating (it reached "
            f"{speed:.4g}): skip fixed points when updating velocity too; their velocity stays 0",
        )
    else:
        ctx.add(name, "pass", "fixed points stay, velocity 0")


def _check_trajectory(ctx, probe, method):
    p = ctx.probes[probe]
    frames = p.frames
    name = f"{frames} frames from the {'handout’s start' if probe == 'handout' else probe} match the answer key"
    if probe_missing(ctx, probe, name):
        return
    x, v = ctx.traj(probe)
    method = method or ("heun-seed" if ctx.task == 7 else "semi-implicit-euler")
    pinned = p.fixed.astype(bool)
    xr, vr = p.x0, p.v0
    scale = max(np.abs(p.x0).max(), 1.0)
    for f in range(1, frames + 1):
        xr, vr = one_step(ctx.forces, Form("handout", method), xr, vr, H, pinned)
        err = np.abs(xr - x[f]).max() / scale
        if not np.isfinite(err) or err > TRAJECTORY:
            i = int(np.nanargmax(np.abs(xr - x[f]).max(axis=1))) if np.isfinite(x[f]).all() else 0
            ctx.add(name, "fail", f"frame {f}: knot {i} should be at {_fmt(xr[i])}, found {_fmt(x[f][i])}")
            return
    extra = ""
    if probe == "handout":
        ys = x[:, 1, 1]
        extra = f"; p1's y stays within [{ys.min():.3f}, {ys.max():.3f}] (the handout's constants: [9.789, 50.211])"
    ctx.add(name, "pass", f"{method}, every frame within {TRAJECTORY:g} of the answer key{extra}")


def _check_meet(ctx):
    name = "no NaN when two points meet (l = 0)"
    if probe_missing(ctx, "meet", name):
        return
    x, v = ctx.traj("meet")
    if np.isfinite(x).all() and np.isfinite(v).all():
        ctx.add(name, "pass", "two knots on top of each other stay finite")
    else:
        ctx.add(
            name,
            "fail",
            "NaN when two knots meet: e = (p1 − p0)/l divides by zero when l = 0; give no spring force then",
        )


CHECKS = {1: check_task1, 2: check_task2}
CHECKS.update({t: check_chain for t in range(3, 9)})
