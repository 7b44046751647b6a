"""A run as the replay page stores it: the scene's facts (what to draw, from the Config), and each run's
positions quantised to int16 inside the run's bounding box, base64 in the page.

Precision: each axis is split into 65534 steps between the run's smallest and largest coordinate, so a stored
coordinate is within half a step (the box's side / 131068) of the trace's; -32768 marks a non-finite one. The
page keeps at most MAX_FPS frames a simulated second, and a net at most MAX_SIDE knots a side (the drape's 128
become 25: a screen shows no more), which is what keeps ten seconds of task 8 far below 2 MB.
"""

import base64
import json
import math

import numpy as np

MAX_FPS = 30  # frames kept a simulated second: the page plays them as a video would
MAX_SIDE = 25  # knots kept along each side of a net: one every few pixels of the canvas
STEPS = 65534  # int16 values -32767..32767 span the box; -32768 is a non-finite coordinate
NOT_FINITE = -32768


def scene_facts(cfg):
    """What the page needs of a Config to draw its runs (also written into a trace's .npz as `scene`)."""
    from sim.setup.presets import TASK_TITLES

    return {
        "task": str(cfg.task),
        "title": TASK_TITLES.get(str(cfg.task), str(cfg.task)),
        "integrator": cfg.integrator,
        "dt": float(cfg.dt),
        "dim": int(cfg.dim),
        "grid": list(cfg.size) if cfg.scene == "net" else None,
        "spacing": float(cfg.spacing),
        "l0": float(cfg.l0),
        "active": int(cfg.active),
        "springs": cfg.motion == "physics",  # tasks 1-2 move the star by hand: no spring to stretch
        "sphere": [float(s) for s in cfg.sphere] if cfg.sphere else None,
    }


def facts_json(cfg):
    return json.dumps(scene_facts(cfg))


def stride_of(dt):
    """Trace frames per page frame: never more than MAX_FPS page frames a simulated second."""
    return max(1, math.ceil(1.0 / (MAX_FPS * dt) - 1e-9))


def kept_knots(facts, knots):
    """(knot indices kept, lines between them as index pairs into that list, each line's rest length or 0)."""
    if facts["grid"]:
        ni, nj = facts["grid"]
        rows = np.unique(np.linspace(0, ni - 1, min(ni, MAX_SIDE)).round().astype(int))
        cols = np.unique(np.linspace(0, nj - 1, min(nj, MAX_SIDE)).round().astype(int))
        keep = (rows[:, None] * nj + cols[None, :]).ravel()
        at = np.arange(len(rows) * len(cols)).reshape(len(rows), len(cols))
        lines, rest = [], []
        for a in range(len(rows)):  # along a row, then along a column: the structural springs, thinned
            for b in range(len(cols) - 1):
                lines.append((at[a, b], at[a, b + 1]))
                rest.append((cols[b + 1] - cols[b]) * facts["spacing"])
        for a in range(len(rows) - 1):
            for b in range(len(cols)):
                lines.append((at[a, b], at[a + 1, b]))
                rest.append((rows[a + 1] - rows[a]) * facts["spacing"])
        return keep, lines, rest
    keep = np.arange(knots)
    lines = [(i, i + 1) for i in range(knots - 1)]
    springs = facts["springs"]
    rest = [facts["l0"] if springs and i < facts["active"] - 1 else 0.0 for i in range(knots - 1)]
    return keep, lines, rest


def quantise(x):
    """(int16 array, lo, step) per axis of x (..., D): x ≈ lo + (q + 32767) * step, within step / 2."""
    x = np.asarray(x, float)
    finite = np.isfinite(x)
    flat = np.where(finite, x, np.nan).reshape(-1, x.shape[-1])
    lo = np.nanmin(flat, axis=0) if finite.any() else np.zeros(x.shape[-1])
    hi = np.nanmax(flat, axis=0) if finite.any() else np.zeros(x.shape[-1])
    lo, hi = np.nan_to_num(lo), np.nan_to_num(hi)
    step = np.where(hi > lo, (hi - lo) / STEPS, 1.0)
    q = np.rint((np.where(finite, x, lo) - lo) / step) - 32767
    q = np.where(finite, np.clip(q, -32767, 32767), NOT_FINITE).astype("<i2")
    return q, lo, step


def b64(array):
    return base64.b64encode(np.ascontiguousarray(array).tobytes()).decode("ascii")


def pack(facts, data, label, colour):
    """One run (trace's arrays `data`: x, energy, fixed) as the page's JSON: frames strided, knots thinned."""
    x = np.asarray(data["x"])
    stride = stride_of(facts["dt"])
    frames = np.arange(0, len(x), stride)
    keep, lines, rest = kept_knots(facts, x.shape[1])
    q, lo, step = quantise(x[frames][:, keep, :])
    fixed = np.flatnonzero(np.asarray(data["fixed"])[keep] != 0)
    return {
        "label": label,
        "colour": colour,
        "dim": int(x.shape[2]),
        "knots": keep.tolist(),
        "lines": [[int(a), int(b)] for a, b in lines],
        "rest": [round(float(r), 9) for r in rest],
        "fixed": fixed.tolist(),
        "lo": lo.tolist(),
        "step": step.tolist(),
        "q": b64(q),
        "energy": b64(np.asarray(data["energy"], "<f4")[frames]),
        "frames": int(len(frames)),
    }
