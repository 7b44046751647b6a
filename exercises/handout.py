"""Each physics task's answer key as numbers: its constants, the springs it has, and the probes the checker runs.

Three variants of the submission run (exercises/runner.py rewrites the module's constants):
- "written": the file as it is, at the handout's dt; the update rule, fixed points, whole trajectories, l = 0;
- "small-dt": dt = DT0 only, tiny, so that Δv = a·dt for every method and loop order; measures the forces;
- "changed": every constant changed (DT0 too); the forces must follow, so a literal where a constant belongs,
  or a mass used the wrong way, shows as a term that did not change as it should.
"""

from dataclasses import dataclass

import numpy as np

from sim.settings import STAR

from .measure import REST_FACTOR, chain_stencil, net_stencil, rest_state
from .sandbox import Probe, Variant

H = 1.0 / 60.0  # the handout's dt
DT0 = 1e-6  # the measuring variants' dt
CHANGE = {"k": 1.37, "c": 0.73, "l0": 1.19, "h": 1.23, "g": 1.29}  # factors in the "changed" variant
M1 = 1.61  # m in the "changed" variant (the handout's m is 1)
FIT_PROBES = {"chain": 12, "net": 32}


@dataclass
class Key:
    """The handout's constants of a physics task and the springs it has."""

    task: int
    k: float
    c: float
    m: float
    g: tuple
    rest: float  # l0 (chain) or h (net)
    dt: float = H

    @property
    def net(self):
        return self.task == 8

    @property
    def names(self):
        """The module constants the task's template defines."""
        names = ["dt", "k", "m"]
        names += ["h"] if self.net else ["l0"]
        names += ["g"] if self.task >= 5 else []
        names += ["c"] if self.task >= 6 else []
        return names

    def stencil(self):
        return net_stencil(10, 10) if self.net else chain_stencil(6)

    def fitted(self):
        """The knots whose forces are measured: only p1 in task 3, every knot otherwise."""
        return np.array([1]) if self.task == 3 else np.arange(self.stencil().n)

    def present(self, stencil):
        """(n, S) bool: the slots where the handout has a spring."""
        have = stencil.partner >= 0
        if self.task == 3:
            have = np.zeros_like(have)
            have[1, 0] = have[0, 1] = True
        return have

    def rest_of(self, stencil, rest=None):
        """(S,) rest length of each slot's spring."""
        rest = self.rest if rest is None else rest
        return np.array([REST_FACTOR[c] * rest for c in stencil.cls])

    def changed(self):
        """The constants of the "changed" variant."""
        out = {"dt": DT0, "k": self.k * CHANGE["k"], "m": M1}
        out["h" if self.net else "l0"] = self.rest * CHANGE["h" if self.net else "l0"]
        if self.task >= 5:
            out["g"] = tuple(float(x) * CHANGE["g"] for x in self.g)
        if self.task >= 6:
            out["c"] = self.c * CHANGE["c"]
        return out

    def as_changed(self):
        ch = self.changed()
        return Key(
            self.task,
            ch["k"],
            ch.get("c", self.c),
            ch["m"],
            ch.get("g", self.g),
            ch.get("h", ch.get("l0", self.rest)),
            DT0,
        )


def key_for(task):
    if task == 8:
        return Key(8, 300.0, 5.0, 1.0, (0.0, -9.8, 0.0), 1.0)
    return Key(task, 300.0, 5.0 if task >= 6 else 0.0, 1.0, (0.0, -980.0) if task >= 5 else (0.0, 0.0), 30.0)


def _fit_probes(key, rest, rng):
    st = key.stencil()
    count = FIT_PROBES["net" if key.net else "chain"]
    speed = 3.0 if key.net else 100.0
    none = np.zeros(st.n, int)
    x = rest_state(st, rest, rng)
    u = rng.normal(0, 1, x.shape[1])
    u *= speed * 3 / np.linalg.norm(u)
    probes = [Probe("drift", x, np.broadcast_to(u, x.shape).copy(), none, 1)]
    for r in range(count):
        x = rest_state(st, rest, rng, stretch=0.3)
        probes.append(Probe(f"fit{r}", x, rng.normal(0, speed, x.shape), none, 1))
    return probes


def variants_for(task, rng):
    key = key_for(task)
    written = _written_probes(key, rng)
    small = Variant("small-dt", {"dt": DT0}, _fit_probes(key, key.rest, rng))
    changed = key.changed()
    moved = Variant("changed", changed, _fit_probes(key, changed.get("h", changed.get("l0")), rng))
    return [Variant("written", {}, written), small, moved]


def _written_probes(key, rng):
    """Two random states (the update rule, fixed points), a whole trajectory, and two knots on top of each other."""
    star = np.array(STAR, float)
    zeros = np.zeros_like(star)
    fixed0 = np.array([1, 0, 0, 0, 0, 0])
    if key.task == 3:
        two = star.copy()
        two[0], two[1] = (0.0, 0.0), (0.0, 50.0)
        probes = [Probe("handout", two, zeros, fixed0, 60)]
        for name in ("random", "random2"):
            rand = star.copy()
            rand[1] = rand[0] + 30.0 * rng.uniform(0.6, 1.4) * _unit(rng, 2)
            v = zeros.copy()
            v[1] = rng.normal(0, 50, 2)
            probes.append(Probe(name, rand, v, fixed0, 1))
        return probes
    if key.task < 8:
        st, rest, speed, fixed = chain_stencil(6), 30.0, 30.0, np.array([1, 0, 0, 1, 0, 0])
        start, long_name, long_fixed, meet_pair = star, "star", fixed0, (2, 1)
    else:
        from sim import build
        from sim.topology import start_positions

        cfg = build("8")
        st, rest, speed = net_stencil(10, 10), 1.0, 0.5
        start = start_positions(cfg)
        long_fixed = np.zeros(len(start), int)
        long_fixed[list(cfg.fixed_indices)] = 1
        fixed = long_fixed.copy()
        fixed[45] = 1
        long_name, meet_pair = "net", (12, 11)
    probes = []
    for name in ("random", "random2"):
        x = rest_state(st, rest, rng, stretch=0.3)
        v = rng.normal(0, speed, x.shape)
        v[fixed == 1] = 0.0
        probes.append(Probe(name, x, v, fixed, 1))
    meet = start.copy()
    meet[meet_pair[0]] = meet[meet_pair[1]]
    probes.append(Probe(long_name, start, np.zeros_like(start), long_fixed, 30 if key.net else 60))
    probes.append(Probe("meet", meet, np.zeros_like(start), long_fixed, 2))
    return probes


def _unit(rng, dim):
    u = rng.normal(0, 1, dim)
    return u / np.linalg.norm(u)


def springs_of(key, stencil, rest=None):
    """The answer key's spring list (a, b, rest) for sim.reference.SpringModel."""
    have = key.present(stencil)
    rests = key.rest_of(stencil, rest)
    rows = [
        (i, p, rests[s]) for i in range(stencil.n) for s, p in enumerate(stencil.partner[i]) if have[i, s] and p > i
    ]
    return np.array(rows, float).reshape(-1, 3)


def degree(key, stencil):
    return key.present(stencil).sum(axis=1)


def fmt(p):
    if np.ndim(p) == 0:
        return f"{float(p):.4g}"
    p = np.asarray(p, float)
    top = np.abs(p).max() if p.size else 0.0
    p = np.where(np.abs(p) < 1e-6 * top, 0.0, p)  # measurement noise on a zero component reads as 0
    return "(" + ", ".join(f"{float(c):.4g}" for c in p) + ")"


def fmt_dt(dt):
    """A dt with its 1/N reading when it has one: '0.03333 (1/30)'."""
    if dt > 0 and abs(1 / dt - round(1 / dt)) < 1e-6 * (1 / dt) and round(1 / dt) > 1:
        return f"{dt:.4g} (1/{round(1 / dt)})"
    return f"{dt:.4g}"
