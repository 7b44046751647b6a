"""The net's semi-implicit Euler step, vectorised in NumPy: the benchmark's baseline, on the same physics as the
Taichi scene (the stencil of spring offsets as array slices, each spring computed once for both its knots)."""

import numpy as np

from ..physics import terms
from ..setup import topology


class NumpyNet:
    def __init__(self, cfg, dtype=np.float32):
        self.cfg, self.dtype = cfg, dtype
        self.ni, self.nj = cfg.size
        self.x = topology.start_positions(cfg).reshape(self.ni, self.nj, 3).astype(dtype)
        self.v = np.zeros_like(self.x)
        pinned = np.zeros(self.ni * self.nj, bool)
        pinned[list(cfg.fixed_indices)] = True
        self.free = (~pinned).reshape(self.ni, self.nj, 1).astype(dtype)
        self.half = topology.half_stencil(cfg)
        self.g, self.drag = np.asarray(cfg.g, dtype), cfg.drag  # the knot terms' constants (sim/physics/terms.py)
        self.sphere = np.asarray(cfg.sphere, dtype) if cfg.sphere else None

    def _slices(self, di, dj):
        """(knot a, knot b = a + (di, dj)) as two views of the grid."""
        ni, nj = self.ni, self.nj
        a = (slice(max(0, -di), ni - max(0, di)), slice(max(0, -dj), nj - max(0, dj)))
        b = (slice(max(0, di), ni + min(0, di)), slice(max(0, dj), nj + min(0, dj)))
        return a, b

    def step(self, h):
        cfg, x, v = self.cfg, self.x, self.v
        f = np.zeros_like(x)
        for di, dj, rest in self.half:
            a, b = self._slices(di, dj)
            d = x[b] - x[a]
            length = np.sqrt(np.einsum("ijk,ijk->ij", d, d))[..., None]
            e = d / np.maximum(length, 1e-30)
            fb = -cfg.k * (length - rest) * e
            if cfg.c > 0:
                dv = v[b] - v[a]
                fb -= cfg.c * (np.einsum("ijk,ijk->ij", dv, e)[..., None] * e if cfg.damper == "axial" else dv)
            f[b] += fb
            f[a] -= fb
        acc = terms.numpy_accel(self, f / cfg.m, v)
        v += h * acc * self.free
        x += h * v
        if self.sphere is not None:
            centre, radius = self.sphere[:3], self.sphere[3]
            off = x - centre
            dist = np.sqrt(np.einsum("ijk,ijk->ij", off, off))[..., None]
            inside = (dist < radius) & (self.free > 0)
            n = off / np.maximum(dist, 1e-12)
            x[:] = np.where(inside, centre + radius * n, x)
            inward = np.minimum(np.einsum("ijk,ijk->ij", v, n)[..., None], 0)
            vc = v - inward * n
            if cfg.friction > 0:  # Coulomb, as in forces.py: tangential speed drops by μ·(inward speed removed)
                normal = np.einsum("ijk,ijk->ij", vc, n)[..., None] * n
                tangent = vc - normal
                speed = np.sqrt(np.einsum("ijk,ijk->ij", tangent, tangent))[..., None]
                vc = normal + np.maximum(0, 1 + cfg.friction * inward / np.maximum(speed, 1e-12)) * tangent
            v[:] = np.where(inside, vc, v)
