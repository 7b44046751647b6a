"""A submission's motion beside the answer key's, for the class report: the trajectory the check already ran (the
preset's start, the first second or half second) and the answer key's from the same start, both thinned to a
few frames and rounded, with the lines to draw between the knots.

Task 1 draws the file's polyline against the handout's star; task 2 the star turned by the handout's matrix;
tasks 3–8 the probe that starts from the preset ("handout", "star" or "net") against sim.twins.reference's step.
"""

import math

import numpy as np

from sim.setup.settings import STAR
from sim.twins.reference import SpringModel

from .answer_key import H, key_for, springs_of

FRAMES = 16  # frames kept of each trajectory (the first, the last and evenly between)
DIGITS = 3
LONG_PROBE = {2: "star", 3: "handout", 8: "net"}


def _thin(x):
    x = np.asarray(x, float)
    keep = np.unique(np.linspace(0, len(x) - 1, min(FRAMES, len(x))).round().astype(int))
    return np.round(np.where(np.isfinite(x[keep]), x[keep], np.nan), DIGITS)


def _as_list(x):
    return [[[None if not np.isfinite(c) else float(c) for c in knot] for knot in frame] for frame in x]


def _edges(task, n):
    if task == 8:
        side = int(round(math.sqrt(n)))
        pairs = [(i * side + j, i * side + j + 1) for i in range(side) for j in range(side - 1)]
        pairs += [(i * side + j, (i + 1) * side + j) for i in range(side - 1) for j in range(side)]
        return pairs
    if task == 3:
        return [(0, 1)]
    return [(i, i + 1) for i in range(n - 1)]


def _reference(task, probe):
    if task == 2:
        c, s = math.cos(2 * math.pi * H), math.sin(2 * math.pi * H)
        frames, x = [probe.x0], probe.x0
        for _ in range(probe.frames):
            x = np.stack([c * x[:, 0] + s * x[:, 1], -s * x[:, 0] + c * x[:, 1]], axis=1)
            frames.append(x)
        return np.array(frames)
    key = key_for(task)
    model = SpringModel(springs_of(key, key.stencil()), key.k, key.c, key.m, key.g)
    method = "heun-seed" if task == 7 else "semi-implicit-euler"
    pinned = probe.fixed.astype(bool)
    frames, x, v = [probe.x0], probe.x0, probe.v0
    for _ in range(probe.frames):
        x, v = model.step(method, x, v, H, pinned)
        frames.append(x)
    return np.array(frames)


def motion(task, run, plan):
    """{dim, edges, student, reference, error}: frames as [frame][knot][coordinate] (None where not finite)."""
    if task == 1:
        star = np.array(STAR, float)
        try:
            mine = np.asarray(run.module.get("position"), float)
            ok = mine.ndim == 2 and mine.shape[1] == 2
        except (TypeError, ValueError):
            ok = False
        return {
            "dim": 2,
            "edges": _edges(1, len(star)),
            "reference": _as_list(star[None]),
            "student": _as_list(mine[None]) if ok else [],
            "student_edges": _edges(1, len(mine)) if ok else [],
            "error": None if ok else "position is not a list of 2D points",
        }
    name = LONG_PROBE.get(task, "star")
    probe = next(p for p in plan[0].probes if p.name == name)
    reference = _thin(_reference(task, probe))
    got = run.results.get(("written", name))
    error = run.errors.get(("written", name))
    if got is None and not error:
        error = "update() did not run"
    student = _thin(got[0]) if got is not None else np.zeros((0,) + reference.shape[1:])
    return {
        "dim": int(probe.x0.shape[1]),
        "edges": _edges(task, len(probe.x0)),
        "student_edges": _edges(task, len(probe.x0)),
        "reference": _as_list(reference),
        "student": _as_list(student),
        "seconds": round(probe.frames * H, 3),
        "error": error,
    }
