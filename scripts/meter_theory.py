"""The README's figures on forward Euler's meter error on the net (task 8): the dense linear theory of the whole net
(every mode, the dampers coupling them) at its start and hanging still, the uncoupled eigenmodes of its stiffness,
the meter, and the coupled theory inside Krylov spaces of growing size. f64 on the CPU, about a minute.

    .venv/bin/python scripts/meter_theory.py [METHOD]   (default: explicit-euler)
"""

import dataclasses
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")

import numpy as np  # noqa: E402

from sim import build, runtime  # noqa: E402
from sim.physics import forces
from sim.theory import stability

runtime.init("cpu", "f64")
from sim.facade.scene import Scene  # noqa: E402


def dense(meter, what, free):
    """The product `what` (M⁻¹K or M⁻¹C) as a matrix on the free coordinates, a column per unit vector."""
    idx = np.flatnonzero(free)
    unit = np.eye(len(free))
    return np.array([meter._product(what, unit[i]) for i in idx])[:, idx].T


def report(sc, method, label):
    m = sc.meter
    free = m._free()
    k, c = dense(m, forces.STIFF, free), dense(m, forces.DAMP, free)
    theory = stability.theory_limit(method, -k, -c)
    print(f"{label}: meter {sc.estimate().stable_dt:.5f} s, dense theory {theory:.5f} s")
    return k, c, free


def main(method):
    cfg = build("8", settings=dict(precision="f64", arch="cpu", integrator=method, substeps=1))
    sc = Scene(cfg)
    k, c, free = report(sc, method, "at the start")
    w2, modes = np.linalg.eigh((k + k.T) / 2)
    live = w2 > 1e-9 * w2.max()
    zeta = np.einsum("ji,jk,ki->i", modes, c, modes)[live] / (2 * np.sqrt(w2[live]))
    uncoupled = stability.theory_limit(method, np.diag(-w2[live]), np.diag(-2 * zeta * np.sqrt(w2[live])), blocks=True)
    print(f"the uncoupled eigenmodes of the whole stiffness: {uncoupled:.5f} s")
    for steps in (12, 24, 48, 96):
        sc.meter.warm.clear()  # cold: the basis has `steps` vectors
        _, _, basis = sc.meter.lanczos(forces.STIFF, steps // 2, free)
        kr = basis @ np.array([sc.meter._product(forces.STIFF, q) for q in basis]).T
        cr = basis @ np.array([sc.meter._product(forces.DAMP, q) for q in basis]).T
        got = stability.theory_limit(method, -(kr + kr.T) / 2, -(cr + cr.T) / 2, start=1e-4, floor=True)
        print(f"coupled damping in a Krylov space of {len(basis)} vectors: {got:.5f} s")
    sc.retune(dataclasses.replace(cfg, substeps=8))  # hang still: 3000 frames at a stable step
    sc.advance(3000)
    report(sc, method, "hanging still")


if __name__ == "__main__":
    from script_args import either, words

    from sim.methods import METHODS

    main((words(__doc__, either(METHODS), "METHOD", most=1) or ["explicit-euler"])[0])
