"""Tasks 1 and 2: the checks, in the handout's order (the physics tasks 3–8 are in items_physics.py). Every name
and message is a key of texts.py, rendered in the reader's language."""

import math

import numpy as np

from sim.setup.settings import STAR

from .answer_key import H
from .texts import fmt, fmt_dt, fmt_pair

# ---- task 1 -----------------------------------------------------------------------------------------------------


def check_task1(ctx):
    pos = ctx.run.module.get("position")
    name = "item.star.closed"
    try:
        pts = np.asarray(pos, float)
    except (TypeError, ValueError):
        pts = None
    if pts is None or pts.ndim != 2 or pts.shape[1] != 2:
        ctx.add(name, "fail", "star.points_bad")
        return
    if pts.shape[0] == 2 and np.allclose(pts, [[0, 0], [0, 50]]):
        ctx.add(name, "fail", "star.not_done")
        return
    if pts.shape[0] != 6 or not np.allclose(pts[0], pts[5], atol=0.01):
        ctx.add(name, "fail", "star.count", n=pts.shape[0], first=fmt(pts[0]), last=fmt(pts[-1]))
        return
    ctx.add(name, "pass", "star.closed_ok")
    five = pts[:5]
    centre = five.mean(axis=0)
    radii = np.linalg.norm(five - centre, axis=1)
    angles = np.degrees(np.arctan2(*(five - centre).T[::-1]))
    steps = (np.diff(np.append(angles, angles[0])) + 360) % 360
    name = "item.star.regular"
    if radii.min() <= 0 or radii.max() - radii.min() > 0.01 * radii.mean():
        ctx.add(name, "fail", "star.radii", radii=str(radii.round(2)))
    elif np.allclose(steps, 144, atol=1) or np.allclose(steps, 216, atol=1):
        ctx.add(name, "pass", "star.regular_ok")
    elif np.allclose(steps, 72, atol=1) or np.allclose(steps, 288, atol=1):
        ctx.add(name, "fail", "star.pentagon")
    else:
        ctx.add(name, "fail", "star.turns", steps=str(steps.round(1)))
    top = five[np.argmax(five[:, 1])]
    if abs(radii.mean() - 80) < 0.5 and np.abs(centre).max() < 0.5 and np.abs(top - [0, 80]).max() < 0.5:
        ctx.add("item.star.place", "pass", "star.place_ok")
    else:
        ctx.add("item.star.place", "fail", "star.place", r=fmt(radii.mean()), c=fmt(centre), top=fmt(top))
    _still(ctx)


def _still(ctx):
    """Task 1's update(): the app calls it every frame, so it must run, and it moves nothing yet."""
    name = "item.star.update"
    if not ctx.run.module.get("has_update"):
        ctx.add(name, "fail", "still.no_update")
    elif ctx.error("still"):
        ctx.add(name, "fail", "still.raised", error=ctx.error("still"))
    elif ctx.traj("still") is None:
        ctx.add(name, "error", "probe.unusable")
    else:
        x, v = ctx.traj("still")
        moved = max(np.abs(x - x[0]).max(), np.abs(v - v[0]).max())
        ctx.add(name, "pass" if moved == 0 else "fail", "still.ok" if moved == 0 else "still.moved", d=fmt(moved))


# ---- task 2 -----------------------------------------------------------------------------------------------------


def _rotation(points, angle, in_place=False):
    c, s = math.cos(angle), math.sin(angle)
    x, y = points[:, 0], points[:, 1]
    xn = c * x + s * y
    yn = -s * (xn if in_place else x) + c * y
    return np.stack([xn, yn], axis=1)


def _frame_matrix(x0, x1):
    """The 2×2 map of one frame, fitted over the points (x1 = x0·Mᵀ)."""
    return np.linalg.lstsq(x0, x1, rcond=None)[0].T


def check_task2(ctx):
    if ctx.probe_missing("star", "item.turn.moves") or ctx.not_done("star", "item.turn.moves"):
        return
    x, _ = ctx.traj("star")
    ctx.add("item.turn.moves", "pass", "turn.moves_ok")
    dt = ctx.constant("dt", H)
    dt = dt if isinstance(dt, float) and dt > 0 else H
    theta = 2 * math.pi * dt
    candidates = {
        "turn.ok": _rotation(x[0], theta),
        "turn.in_place": _rotation(x[0], theta, in_place=True),
        "turn.ccw": _rotation(x[0], -theta),
        "turn.degrees": _rotation(x[0], 360 * dt),
        "turn.to_degrees": _rotation(x[0], math.radians(theta)),
        "turn.in_place_ccw": _rotation(x[0], -theta, in_place=True),
    }
    errs = {k: np.abs(v - x[1]).max() for k, v in candidates.items()}
    best = min(errs, key=errs.get)
    matrix = _frame_matrix(x[0], x[1])
    turned = math.degrees(math.atan2(matrix[0, 1], matrix[0, 0]))
    orthogonal = np.allclose(matrix @ matrix.T, np.eye(2), atol=1e-6)
    if errs[best] <= 1e-6 * 80:
        ctx.add("item.turn.matrix", "pass" if best == "turn.ok" else "fail", best)
    elif orthogonal and np.linalg.det(matrix) > 0:
        ctx.add("item.turn.matrix", "fail", "turn.angle", deg=f"{turned:.4g}", want=f"{360 * H:.4g}")
    else:  # the point that differs most: the others may be right (a mirror keeps the points on its axis)
        i = int(np.argmax(np.abs(candidates["turn.ok"] - x[1]).max(axis=1)))
        want, got = fmt_pair(candidates["turn.ok"][i], x[1][i])
        cause = "turn.mirrored" if orthogonal else "turn.other"
        ctx.add("item.turn.matrix", "fail", cause, a=f"p{i}", want=want, got=got)
    if abs(dt - H) > 1e-9:
        ctx.add("item.turn.dt", "fail", "turn.dt_value", dt=fmt_dt(dt), want=fmt_dt(H))
    else:
        _turn_follows_dt(ctx, x)
    _from_state(ctx, theta)
    _pins(ctx)
    if any(c.id == "item.turn.matrix" and c.status != "pass" for c in ctx.out):
        return  # the size and the period follow from the one frame's map, which that item has judged
    r0, r60 = np.linalg.norm(x[0], axis=1), np.linalg.norm(x[-1], axis=1)
    if np.abs(r60 - r0).max() < 1e-6 * 80:
        ctx.add("item.turn.size", "pass", "size.ok")
    else:
        ctx.add("item.turn.size", "fail", "size.shrinks", r0=f"{r0[0]:.4g}", r60=f"{r60[0]:.4g}")
    off = np.abs(x[-1] - x[0]).max()
    if off < 1e-6 * 80:
        ctx.add("item.turn.period", "pass", "period.ok")
    else:
        turned = math.degrees(math.atan2(x[-1][0][0], x[-1][0][1]) - math.atan2(x[0][0][0], x[0][0][1]))
        ctx.add("item.turn.period", "fail", "period.off", off=f"{off:.4g}", deg=f"{turned % 360:.3g}")


def _from_state(ctx, theta):
    """Points the mouse moved turn from where they are: each frame applies the file's own map of one frame (as
    measured on the star, right or wrong: the matrix item judges it) to the state it is given."""
    name = "item.turn.state"
    if ctx.probe_missing("dragged", name):
        return
    x, _ = ctx.traj("dragged")
    star = ctx.traj("star")[0]
    matrix = _frame_matrix(star[0], star[1])
    want = [x[0]]
    for _ in range(len(x) - 1):
        want.append(want[-1] @ matrix.T)
    off = np.abs(np.array(want) - x).max(axis=2)
    f, i = np.unravel_index(int(np.argmax(off)), off.shape)
    if off[f, i] <= 1e-9 * 80:
        ctx.add(name, "pass", "turn.state_ok")
        return
    start = np.array(STAR, float)
    # back on the handout's star (turned) while it should have turned the dragged points: a stored copy
    stored = min(np.abs(x[f] - _rotation(start, k * theta)).max() for k in range(0, 61))
    want_i, got_i = fmt_pair(want[f][i], x[f][i])
    cause = "turn.snaps_back" if stored < 1e-6 * 80 else "turn.state_off"
    ctx.add(name, "fail", cause, f=int(f), a=f"p{i}", want=want_i, got=got_i)


def _turn_follows_dt(ctx, x):
    """The turned variant (dt = 1/47) must turn by 2π/47, not by the written file's angle."""
    applied = "dt" in ctx.run.module.get("variants", {}).get("turned", {}).get("applied", [])
    t = ctx.traj("star", "turned")
    if not applied or t is None:
        ctx.add("item.turn.dt", "fail", "constants.missing", name="dt")
        return
    angle = lambda xs: math.atan2(*_frame_matrix(xs[0], xs[1])[0, ::-1])  # noqa: E731
    if abs(angle(t[0]) - angle(x)) < 1e-9:  # the same angle at dt = 1/47 as at 1/60
        ctx.add("item.turn.dt", "fail", "constants.literal", name="dt", value=fmt_dt(H))
    else:
        ctx.add("item.turn.dt", "pass", "turn.dt_ok")


def _pins(ctx):
    """A right click pins a point in task 2 too: a point with fixed = 1 or 2 stays where it is, and the free ones
    turn by the file's own map of one frame (as measured on the star: the matrix item judges that map)."""
    name = "item.turn.pins"
    if ctx.probe_missing("pinned", name):
        return
    x, _ = ctx.traj("pinned")
    p = ctx.probes["pinned"]
    star = ctx.traj("star")[0]
    matrix = _frame_matrix(star[0], star[1])
    want = [x[0]]
    for _ in range(len(x) - 1):
        nxt = want[-1] @ matrix.T
        nxt[p.fixed != 0] = x[0][p.fixed != 0]
        want.append(nxt)
    off = np.abs(np.array(want) - x).max(axis=2)
    f, i = np.unravel_index(int(np.argmax(off)), off.shape)
    if off[f, i] <= 1e-9 * 80:
        ctx.add(name, "pass", "turn.pins_ok")
        return
    want_i, got_i = fmt_pair(want[f][i], x[f][i])
    if p.fixed[i] != 0:
        ctx.add(name, "fail", "turn.pin_moved", f=int(f), a=f"p{i}", pin=int(p.fixed[i]), want=want_i, got=got_i)
    else:
        ctx.add(name, "fail", "turn.pin_free", f=int(f), a=f"p{i}", want=want_i, got=got_i)
