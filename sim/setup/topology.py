"""Where knots start and which pairs are springs: a polyline's i±1 neighbours, or a net's stencil of offsets.

No spring list is stored: a knot finds its springs from its own index, so forces are gathered per knot
(race-free, no atomics).
"""

from __future__ import annotations

import math

import numpy as np

# a knot's pin (Model.pin): free, fixed (blue), held by the mouse; either of the last two keeps it still. Here, in
# a module without Taichi, so that the mouse's code (app/window/grab.py) and `biyon doctor` import them where Taichi
# fails
FREE, FIXED, HELD = 0, 1, 2

# Net stencil: (di, dj) offsets along rows i and columns j, half of them (the other half is the negation).
HALF_STENCIL = {
    "structural": ((0, 1), (1, 0)),
    "shear": ((1, 1), (1, -1)),
    "bending": ((0, 2), (2, 0)),
}
REST_FACTOR = {"structural": 1.0, "shear": math.sqrt(2.0), "bending": 2.0}


def half_stencil(cfg):
    """[(di, dj, rest length)] for each enabled spring kind, one direction per spring."""
    return [(di, dj, REST_FACTOR[kind] * cfg.spacing) for kind in cfg.springs for di, dj in HALF_STENCIL[kind]]


def full_stencil(cfg):
    """Both directions: what one knot gathers its forces from."""
    half = half_stencil(cfg)
    return half + [(-di, -dj, rest) for di, dj, rest in half]


def start_positions(cfg) -> np.ndarray:
    if cfg.scene == "net":
        ni, nj = cfg.size
        i, j = np.meshgrid(np.arange(ni), np.arange(nj), indexing="ij")
        x = (j - (nj - 1) / 2.0) * cfg.spacing
        z = (i - (ni - 1) / 2.0) * cfg.spacing
        y = np.full_like(x, cfg.height, dtype=float)
        return np.stack([x, y, z], axis=-1).reshape(ni * nj, 3)
    return np.asarray(cfg.points, dtype=float).reshape(-1, 2)


def springs(cfg) -> np.ndarray:
    """(S, 3) array of (knot a, knot b, rest length): for energy, drawing and the NumPy reference."""
    if cfg.scene != "net":
        count = cfg.active - 1
        a = np.arange(max(count, 0))
        return np.stack([a, a + 1, np.full(len(a), cfg.l0)], axis=1)
    ni, nj = cfg.size
    rows = []
    for di, dj, rest in half_stencil(cfg):
        i, j = np.meshgrid(np.arange(ni), np.arange(nj), indexing="ij")
        ok = (i + di >= 0) & (i + di < ni) & (j + dj >= 0) & (j + dj < nj)
        a = (i * nj + j)[ok]
        b = ((i + di) * nj + (j + dj))[ok]
        rows.append(np.stack([a, b, np.full(len(a), rest)], axis=1))
    return np.concatenate(rows) if rows else np.zeros((0, 3))


def structural_lines(cfg) -> np.ndarray:
    """(L, 2) index pairs that the drawing joins: polyline segments or the net's rows and columns."""
    if cfg.scene != "net":
        a = np.arange(cfg.knots - 1)
        return np.stack([a, a + 1], axis=1)
    ni, nj = cfg.size
    idx = np.arange(ni * nj).reshape(ni, nj)
    rows = np.stack([idx[:, :-1].ravel(), idx[:, 1:].ravel()], axis=1)
    cols = np.stack([idx[:-1, :].ravel(), idx[1:, :].ravel()], axis=1)
    return np.concatenate([rows, cols])


def max_stiffness_sum(cfg) -> float:
    """max over knots of the summed stiffness of its springs (for the cheap bound on ω_max)."""
    pairs = springs(cfg)
    if len(pairs) == 0:
        return 0.0
    degree = np.bincount(pairs[:, :2].astype(int).ravel(), minlength=cfg.knots)
    return float(degree.max()) * cfg.k
