"""The stability meter: the highest frequency of the linearised scene at its current state, and the largest step its
method takes there without gaining energy.

Matrix-free Lanczos on M⁻¹K (K: the springs' stiffness with its transverse part, clamped at zero when compressed)
and on M⁻¹C (the dampers and air drag), whose products are Taichi kernels over the model's own neighbour gather
and whose recurrences run in NumPy (f64). Pinned knots are filtered out. Each Ritz pair (ω_i, u_i) of K gives a
mode with damping ratio ζ_i = u_iᵀM⁻¹Cu_i / (2ω_i), which the method keeps stable up to limit(method, ζ_i)/ω_i;
the most damped direction (γ_max, the top of M⁻¹C) adds the pure-damping bound damping_limit(method)/γ_max, and
for forward Euler on small scenes the coupled theory in a larger Krylov space (coupled_limit). The estimate is the
smallest of these. Lanczos starts from the last top Ritz vector (warm start), so a refresh every
frame converges in a few steps. The cheap bound ω_max² ≤ 2·max Σk/m (stability.py) stays the fallback.
"""

import math

import numpy as np
import taichi as ti

from .. import methods as registry
from .. import runtime
from ..frontend import data_oriented
from ..physics import forces, terms
from . import stability
from .stability import Estimate

STEPS_K = 24  # Lanczos steps on M⁻¹K from a warm start (twice from a cold one): its top Ritz values converge first
STEPS_C = 12  # ... and on M⁻¹C, for its largest eigenvalue only
# Forward Euler keeps a mode stable only up to h = 2·Re(−λ)/|λ|², which along-spring dampers make nearly equal for
# dozens of modes across the spectrum: there the coupling between them sets the limit, and the uncoupled Ritz
# modes were over on task 8 (docs/stability.md, the meter). On scenes of at most COUPLED_MAX free coordinates it
# also takes the coupled theory inside a Krylov space of COUPLED_STEPS vectors (task 8's 288: 64 vectors gave
# 0.02207 s, 96 and 128 0.02175 s, the dense theory 0.02172 s)
COUPLED_MAX = 1024
COUPLED_STEPS = 96


@data_oriented
class Meter:
    def __init__(self, model, state, fs):
        self.md, self.st = model, state
        self.w = fs.vector(model.dim, runtime.real(), model.n)  # the vector a product is taken of
        self.warm = {}  # product -> the last top Ritz vector

    @ti.kernel
    def _apply(self, what: ti.template(), wa: ti.types.ndarray(), out: ti.types.ndarray()):
        """out = M⁻¹K·w or M⁻¹C·w (what), w taken in from wa: one launch a product (from_numpy and to_numpy would
        be two more, and a kernel each to compile in every scene)."""
        for i in range(self.md.n):
            for d in ti.static(range(self.md.dim)):
                self.w[i][d] = wa[i, d]
        for i in range(self.md.n):
            o = self.w[i] * 0
            if i < self.md.active and self.md.pin[i] == 0:
                o = self.md.spring_sum(i, self.st.x, self.st.v, self.w, what) / self.md.m[None]
                if ti.static(what == forces.DAMP):
                    for term in ti.static(terms.on(self.md, "damping")):
                        o += term.damping(self.md, self.w[i])
            for d in ti.static(range(self.md.dim)):
                out[i, d] = o[d]

    def _product(self, what, vec):
        out = np.empty((self.md.n, self.md.dim))
        self._apply(what, vec.reshape(self.md.n, self.md.dim).astype(runtime.np_real()), out)
        return out.reshape(-1)

    def _free(self):
        free = (self.md.pin.to_numpy() == 0) & (np.arange(self.md.n) < self.md.active)
        return np.repeat(free, self.md.dim).astype(np.float64)

    def lanczos(self, what, steps, free, warm=True):
        """(Ritz values, their coefficients S, the Lanczos basis V as rows) of the product `what` on the free
        coordinates: the Ritz vectors are V.T @ S. warm=False: `steps` steps from the last top Ritz vector,
        which is kept as it was."""
        rng = np.random.default_rng(len(free))
        q = self.warm.get(what)
        if q is None or len(q) != len(free):
            q, steps = rng.normal(size=len(free)), 2 * steps if warm else steps  # cold: twice the steps
        q = q * free + 1e-3 * rng.normal(size=len(free)) * free  # a little noise: no invariant subspace trap
        q /= max(np.linalg.norm(q), 1e-300)
        count = min(steps, int(free.sum()))
        basis, alpha, beta = np.zeros((count, len(free))), [], []
        for j in range(count):
            basis[j] = q
            w = self._product(what, q)
            alpha.append(float(q @ w))
            for _ in range(2):  # full reorthogonalisation (twice is enough), cheap at these sizes
                w -= basis[: j + 1].T @ (basis[: j + 1] @ w)
            b = float(np.linalg.norm(w))
            if b <= 1e-10 * max(abs(alpha[-1]), 1e-300) or j == count - 1:
                break
            beta.append(b)
            q = w / b
        n = len(alpha)
        t = np.diag(alpha) + np.diag(beta[: n - 1], 1) + np.diag(beta[: n - 1], -1)
        theta, s = np.linalg.eigh(t)
        if warm:
            self.warm[what] = basis[:n].T @ s[:, -1]
        return theta, s, basis[:n]

    def estimate(self, cfg):
        """An Estimate at the state as it is now, for cfg's method (its damper, drag and constants as set)."""
        method = cfg.method
        free = self._free()
        if method.kind == registry.IMPLICIT or not free.any():
            return Estimate(stability.omega_max(cfg), math.inf, "lanczos")
        theta, s, basis = self.lanczos(forces.STIFF, STEPS_K, free)
        if not np.all(np.isfinite(theta)):
            return stability.estimate_bound(cfg)
        omega = np.sqrt(np.maximum(theta, 0.0))
        damped = self.md.damped or bool(terms.on(self.md, "damping"))
        zeta = np.zeros_like(omega)
        if damped:  # each Ritz mode's damping ratio from the dampers projected on the Krylov basis
            c_basis = np.array([self._product(forces.DAMP, q) for q in basis])
            reduced = s.T @ (basis @ c_basis.T) @ s
            zeta = np.maximum(np.diag(reduced), 0.0) / (2.0 * np.maximum(omega, 1e-300))
        live = omega > 1e-9 * max(omega.max(), 1e-300)
        best = mode_limit(cfg.integrator, omega[live], zeta[live])
        if damped:
            gamma = float(self.lanczos(forces.DAMP, STEPS_C, free)[0].max())
            if gamma > 0:
                best = min(best, stability.damping_limit(cfg.integrator) / gamma)
            if len(method.polynomial() or ()) == 2 and free.sum() <= COUPLED_MAX:  # R(z) = 1 + z: forward Euler
                best = min(best, self.coupled_limit(cfg.integrator, free, omega.max()))
        return Estimate(float(omega.max()), float(best), "lanczos")

    def coupled_limit(self, method, free, top):
        """The method's exact linear theory on the scene projected on a Krylov space of M⁻¹K of COUPLED_STEPS
        vectors, with the projected dampers coupling its modes (from the whole space on small scenes)."""
        theta, s, basis = self.lanczos(forces.STIFF, COUPLED_STEPS, free, warm=False)
        kr = (s * theta) @ s.T  # the projection of M⁻¹K: Lanczos's tridiagonal matrix
        cb = np.array([self._product(forces.DAMP, q) for q in basis])
        cr = basis @ cb.T
        return stability.theory_limit(method, -kr, -(cr + cr.T) / 2, start=1e-4 / top, hi=1e3 / top, floor=True)


def mode_limit(method, omega, zeta):
    """The largest h at which every mode x'' = -ω_i²x - 2ζ_iω_i·x' stays stable under `method`: the system's exact
    theory (stability.theory_limit) on the uncoupled modes, checked mode by mode (2×2 or 3×3 blocks)."""
    if len(omega) == 0:
        return math.inf
    jx, jv = np.diag(-(omega**2)), np.diag(-2.0 * zeta * omega)
    top = omega.max()  # a step under 1e-4/ω_max counts as never stable
    return stability.theory_limit(method, jx, jv, start=1e-4 / top, hi=1e3 / top, blocks=True, floor=True)
