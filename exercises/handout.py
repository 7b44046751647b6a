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
NET = (10, 10)  # the handout's net (NI, NJ)
RESIZED = (7, 12)  # the "resized" variant's net: not square, so that i * NI + j in place of i * NJ + j shows
AGAIN = "again"  # the last probe of a measuring variant: its first fit probe's state run again
CLOSE = 0.02  # the "close" probe: two knots this fraction of the spacing apart (a threshold on l shows)
HELD_FRAMES = 3  # frames of a "held" probe: more than one, so that what one frame leaves behind shows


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

    def stencil(self, shape=None):
        """The knots' possible partners: the handout's 10×10 net or 6-point chain, or a net of `shape`."""
        if self.net:
            return net_stencil(*(shape or NET))
        return chain_stencil(6)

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
    # fit0's state once more, after every other: a file without memory gives the same frame again
    probes.append(Probe(AGAIN, probes[1].x0, probes[1].v0, none, 1))
    return probes


def variants_for(task, rng):
    key = key_for(task)
    written = _written_probes(key, rng) + held_probes(key, key.stencil(), rng)
    small = Variant("small-dt", {"dt": DT0}, _fit_probes(key, key.rest, rng))
    changed = key.changed()
    moved = Variant("changed", changed, _fit_probes(key, changed.get("h", changed.get("l0")), rng))
    out = [Variant("written", {}, written), small, moved]
    if key.net:
        sized = {"NI": RESIZED[0], "NJ": RESIZED[1]}
        out.append(Variant("resized", sized, held_probes(key, key.stencil(RESIZED), rng)))
    return out


def held_probes(key, st, rng, count=2):
    """Random states in which some knots are fixed (1) and some held by the mouse (2), the ends or corners among
    them, each run HELD_FRAMES frames: every pin value the app writes, on knots the preset never pins."""
    n = st.n
    probes = []
    for r in range(count):
        x = rest_state(st, key.rest, rng, stretch=0.3)
        fixed = np.zeros(n, int)
        if key.task == 3:  # p0 fixed or held; p1 free or held (the other four points take no part)
            fixed[0] = rng.integers(1, 3)
            fixed[1] = 2 * (r % 2)
        else:
            ends = [0, n - 1] if not key.net else [0, st.shape[1] - 1, n - st.shape[1], n - 1]
            some = rng.choice(n, size=max(2, n // 5), replace=False)
            for i in [*ends[r % 2 :: 2], *some]:
                fixed[i] = rng.integers(1, 3)
            fixed[rng.choice(np.flatnonzero(fixed))] = 2  # at least one knot held
        speed = 3.0 if key.net else 100.0
        v = rng.normal(0, speed, x.shape)
        if key.task == 3:
            v[np.arange(n) != 1] = 0.0  # only p1 takes part: the others stay at rest
        v[fixed != 0] = 0.0  # the app zeroes a knot's velocity when it pins or grabs it
        probes.append(Probe(f"held{r}", x, v, fixed, HELD_FRAMES))
    return probes


def _written_probes(key, rng):
    """Two random states (the update rule, fixed points), a whole trajectory, two knots on top of each other, and
    two knots very close."""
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
        close = two.copy()
        close[1] = close[0] + CLOSE * 30.0 * _unit(rng, 2)
        probes.append(Probe("close", close, zeros, fixed0, 2))
        meet = two.copy()
        meet[1] = meet[0]  # p1 dragged onto p0
        probes.append(Probe("meet", meet, zeros, fixed0, 2))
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
    close = start.copy()
    close[meet_pair[0]] = close[meet_pair[1]] + CLOSE * rest * _unit(rng, start.shape[1])
    probes.append(Probe("close", close, np.zeros_like(start), long_fixed, 2))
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


def fmt(p, digits=4):
    if np.ndim(p) == 0:
        return f"{float(p):.{digits}g}"
    p = np.asarray(p, float)
    top = np.abs(p).max() if p.size else 0.0
    p = np.where(np.abs(p) < 1e-6 * top, 0.0, p)  # measurement noise on a zero component reads as 0
    return "(" + ", ".join(f"{float(c):.{digits}g}" for c in p) + ")"


def fmt_pair(want, got):
    """Both values to the fewest digits (4 at least, 15 at most) at which they read differently."""
    for digits in range(4, 16):
        a, b = fmt(want, digits), fmt(got, digits)
        if a != b:
            return a, b
    return a, b


def fmt_dt(dt):
    """A dt with its 1/N reading when it has one: '0.03333 (1/30)'."""
    if dt > 0 and abs(1 / dt - round(1 / dt)) < 1e-6 * (1 / dt) and round(1 / dt) > 1:
        return f"{dt:.4g} (1/{round(1 / dt)})"
    return f"{dt:.4g}"
