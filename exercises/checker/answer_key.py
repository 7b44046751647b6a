"""The answer key of each physics task: the handout's constants (sim/setup/presets.py's tasks, where the app reads
them too), the springs it has, and the constants of the "changed" variant the checker runs a submission as.

Three variants of the submission run (exercises/checker/runner.py rewrites the module's constants; the probes
are in probes.py):
- "written": the file as it is, at the handout's dt; the update rule, fixed points, whole trajectories, l = 0;
- "small-dt": dt = DT0 only, tiny, so that Δv = a·dt for every method and loop order; measures the forces;
- "changed": every constant changed (DT0 too); the forces must follow, so a literal where a constant belongs,
  or a mass used the wrong way, shows as a term that did not change as it should;
- "resized" (task 8): a net of another, not square, size;
- "alone.position" (tasks 4–7): a chain of LONGER points (the file's `position`, whose length sizes its fields):
  a loop written for six points shows; it runs with the "alone." ones;
- "alone.<name>": one constant changed, the others as the handout's, at the handout's dt (dt itself: ALONE_DT):
  a mistake that one change hides behind another shows in one of them. They run after the others, in the same
  child, and only when every item has passed on those (results.py): a file that fails already learns nothing
  from them.
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from sim.setup.presets import preset
from sim.setup.settings import STAR

from .fit import REST_FACTOR, chain_stencil, net_stencil

H = preset(6).dt  # the handout's dt
DT0 = 1e-6  # the measuring variants' dt
DT1 = 1e-5  # the second measuring dt, asked only when a term fails: a term scaled by dt grows tenfold (scaling.py)
CHANGE = {"k": 1.37, "c": 0.73, "l0": 1.19, "h": 1.23, "g": 1.29}  # factors in the "changed" variant
M1 = 1.61  # m in the "changed" variant (the handout's m is 1)
NET = preset(8).size  # the handout's net (NI, NJ)
CHAIN = len(STAR)  # the handout's chain: the star's six points
RESIZED = (7, 12)  # the "resized" variant's net: not square, so that i * NI + j in place of i * NJ + j shows
LONGER = 9  # the "alone.position" variant's chain: nine points, where the handout's has six
ALONE_DT = 1.0 / 47.0  # dt in the variant that changes dt alone: a frame of another ordinary length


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
        """The knots' possible partners: the handout's 10×10 net or 6-point chain, or a net of `shape` (NI, NJ) or
        a chain of `shape` points."""
        if self.net:
            return net_stencil(*(shape or NET))
        return chain_stencil(shape or CHAIN)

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
        return self._with(self.changed())

    def _with(self, ch):
        return dataclasses.replace(
            self,
            k=ch.get("k", self.k),
            c=ch.get("c", self.c),
            m=ch.get("m", self.m),
            g=ch.get("g", self.g),
            rest=ch.get("h", ch.get("l0", self.rest)),
            dt=ch.get("dt", self.dt),
        )

    def alone(self, name):
        """(overrides, Key) of the variant that changes `name` alone, at the handout's dt: the "changed" value of
        a constant, ALONE_DT for dt. (NI and NJ change together, in the "resized" variant's net, not square.)"""
        if name == "position":  # a longer chain, its knots on a line at the rest length: the probes place them
            return {name: [(self.rest * (i - (LONGER - 1) / 2), 80.0) for i in range(LONGER)]}, self
        value = ALONE_DT if name == "dt" else self.changed()[name]
        return {name: value}, self._with({name: value})


def key_for(task):
    """The handout's constants of task 3–8, as the app's preset of that task holds them."""
    cfg = preset(task)
    g = tuple(float(x) for x in cfg.g)
    return Key(task, cfg.k, cfg.c, cfg.m, g, cfg.spacing if task == 8 else cfg.l0, cfg.dt)


def springs_of(key, stencil, rest=None):
    """The answer key's spring list (a, b, rest) for sim.twins.reference.SpringModel."""
    have = key.present(stencil)
    rests = key.rest_of(stencil, rest)
    rows = [
        (i, p, rests[s]) for i in range(stencil.n) for s, p in enumerate(stencil.partner[i]) if have[i, s] and p > i
    ]
    return np.array(rows, float).reshape(-1, 3)
