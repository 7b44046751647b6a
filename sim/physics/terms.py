"""The forces on one knot that are not springs, each written once, with everything that reads it: a term is one
class here and one entry in KNOT_TERMS. Every reader loops over KNOT_TERMS:

- `fields` and `set`: the run-time constants that it reads, as the Model's 0-D fields (so that sliders need no
  recompile), made with the Model and set from the Config or a slider's value, by name (Model.set_params);
- `accel`: its part of the acceleration, added to the springs' f/m (Model.accel_of: every explicit step, the
  lanes, the implicit solver's right-hand side);
- `damping`: -∂a/∂v · w, for a term that depends on the velocity (the implicit step's matrix, the meter's M⁻¹C);
  None for one that does not;
- `energy`: its potential energy at one knot (the scene's energy sum); None for a dissipative term;
- `numpy`: the same acceleration in NumPy (sim/twins/reference.py's SpringModel, the checker's answer key, and
  sim/twins/numpy_net.py), which the tests hold the Taichi terms to.

`on(cfg)` is the term's compile-time switch, read once by the Model (`md.knot_terms`): a scene compiles only the
terms that it models. Components come as lists (scalars for one knot, or lane vectors: sim/step/lanes.py), as in
forces.py.
The spring and its damper are the per-spring terms, in forces.py, summed over a knot's springs by
Model.spring_sum. A term that depends on x would also need its stiffness in the implicit step and the meter.

This module imports no Taichi: the NumPy halves are read by processes that never start it (the checker's parent,
`biyon doctor`). The Taichi halves are marked `@taichi_func` and become ti.funcs at their first call, which
comes from Taichi's compiler.
"""

import inspect


class taichi_func:
    """ti.func(fn) with every parameter a ti.template() (inlined, lists and fields passed as they are), made on
    the first call: a call from inside a Taichi kernel or function being compiled. `_is_taichi_function` and
    `func` are what Taichi's compiler reads of a ti.func (so it does not warn of a plain Python call)."""

    _is_taichi_function = True

    def __init__(self, fn):
        self.fn, self.made = fn, None

    def __call__(self, *args):
        if self.made is None:
            import taichi as ti

            self.fn.__annotations__ = {name: ti.template() for name in inspect.signature(self.fn).parameters}
            self.made = ti.func(self.fn)
        return self.made(*args)

    @property
    def func(self):
        return self.made.func


class Gravity:
    """a += g, with the potential -m g·x."""

    @staticmethod
    def on(cfg):
        return cfg.gravity

    @staticmethod
    def fields(md, fs, real):
        md.g = fs.vector(md.dim, real, 1)  # gravity (g[0])

    @staticmethod
    def set(md, cfg, over):
        md.put(md.g, over.get("g", cfg.g), 0)  # the |g| slider's vector, or the Config's

    @staticmethod
    @taichi_func
    def accel(md, v):
        return [md.g[0][a] for a in range(len(v))]  # gravity: g

    damping = None

    @staticmethod
    @taichi_func
    def energy(md, x, m):
        return -m * md.g[0].dot(x)  # potential: -m g·x

    @staticmethod
    def numpy(p, v):
        return p.g


class AirDrag:
    """a -= drag · v: linear air drag, at the rate md.drag (1/s)."""

    @staticmethod
    def on(cfg):
        return cfg.drag > 0

    @staticmethod
    def fields(md, fs, real):
        md.drag = fs.scalar(real)  # air drag rate (1/s)

    @staticmethod
    def set(md, cfg, over):
        md.put(md.drag, cfg.drag)

    @staticmethod
    @taichi_func
    def accel(md, v):
        return [-(md.drag[None] * v[a]) for a in range(len(v))]  # air drag: -drag v

    @staticmethod
    @taichi_func
    def damping(md, w):
        return md.drag[None] * w  # -∂a/∂v · w = drag · w

    energy = None

    @staticmethod
    def numpy(p, v):
        return -(p.drag * v) if p.drag > 0 else 0.0


KNOT_TERMS = (Gravity, AirDrag)


def on(md, part=None):
    """The terms that the Model md models (and that have `part`, e.g. "damping"), in KNOT_TERMS's order."""
    return [t for t in md.knot_terms if part is None or getattr(t, part) is not None]


def numpy_accel(p, a, v):
    """The NumPy acceleration: a (the springs' f/m) plus each knot term of p (p.g, p.drag; p.drag = 0 is none),
    in KNOT_TERMS's order, as Model.accel_of adds them (a + (-b) is a - b, bit for bit)."""
    for t in KNOT_TERMS:
        a = a + t.numpy(p, v)
    return a
