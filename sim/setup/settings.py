"""Every setting of a scene: its type, unit, default, parser and check.

One registry serves `--set key=value`, TOML files, presets and `--help`, so a setting is described once
(the Config it builds is in config.py). Bad input raises ConfigError with one line: which setting, which value,
what is allowed.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from .. import methods
from .parse import SPRING_KINDS as SPRING_KINDS  # re-exported: the names every caller knows
from .parse import Bad as Bad
from .parse import ConfigError as ConfigError
from .parse import _float, _indices, _int, _points, _size, _sphere, _springs, _str, _substeps, _vec
from .parse import show as show

INTEGRATORS = methods.NAMES  # the registry (sim/methods.py) is the one list


@dataclass(frozen=True)
class Setting:
    name: str
    parse: object
    unit: str
    help: str
    choices: tuple = ()
    allowed: str = ""  # what an error line says is allowed
    lo: float | None = None  # bounds on every number the setting holds
    hi: float | None = None
    lo_open: bool = False  # lo itself is not allowed
    compiled: str = (
        "structure"  # structure: a scene compiles its value; switch: only whether it is on; runtime: neither
    )

    def allows(self, x):
        if self.lo is not None and (x < self.lo or (self.lo_open and x == self.lo)):
            return False
        return self.hi is None or x <= self.hi

    @property
    def says(self):
        return self.allowed or ", ".join(self.choices)


# Bounds keep every step finite in f32 (about 3e38): k, c, m, 1/m and g within 1e12, lengths within 1e9, so that
# k·l/m·dt² and its square never overflow before the divergence check sees them.
BIG, FAR = 1e12, 1e9


def _s(name, parse, unit, text, choices=(), allowed="", lo=None, hi=None, lo_open=False, compiled="structure"):
    return Setting(name, parse, unit, text, choices, allowed, lo, hi, lo_open, compiled)


RUNTIME = ("height", "fixed", "k", "m", "l0", "dt", "substeps", "turns", "stretch_limit")  # fields and host values
SWITCHES = ("c", "g", "drag", "sphere", "friction")  # compiled only as on/off (ti.static), their values are fields


SETTINGS = {
    s.name: s
    for s in (
        _s("scene", _str, "", "what the knots form", ("polyline", "net")),
        _s(
            "motion",
            _str,
            "",
            "static: drawn only (task 1); rotate: the handout's matrix (task 2); physics",
            ("static", "rotate", "physics"),
        ),
        _s(
            "points",
            _points,
            "world units",
            "polyline start positions, points=x,y;x,y;...",
            allowed="x,y;x,y;... with 1..100000 points, |x|, |y| <= 1e9",
            lo=-FAR,
            hi=FAR,
        ),
        _s(
            "links",
            _int,
            "",
            "polyline springs from point 0 (-1: every segment; task 3: 1); points past the last spring stay put",
            allowed="-1 (every segment) or 0..points-1",
        ),
        _s(
            "size",
            _size,
            "knots",
            "net size N or ROWSxCOLS (2..1024 each)",
            allowed="N or ROWSxCOLS, 2..1024 each",
            lo=2,
            hi=1024,
        ),
        _s(
            "spacing",
            _float,
            "world units",
            "net spacing h; rest lengths h, sqrt(2)h, 2h follow it",
            allowed="a number > 0, at most 1e9",
            lo=0,
            hi=FAR,
            lo_open=True,
        ),
        _s("height", _float, "world units", "net start height y", allowed="a number, |y| <= 1e9", lo=-FAR, hi=FAR),
        _s(
            "fixed",
            _indices,
            "knot indices",
            "pinned knots: i,j,... | none | corners (net, row-major i*nj+j)",
            allowed="knot indices i,j,..., none, or corners (a net)",
        ),
        _s("k", _float, "N/unit", "spring stiffness (>= 0)", allowed="a number 0..1e12", lo=0, hi=BIG),
        _s(
            "c",
            _float,
            "N·s/unit",
            "damper coefficient (>= 0; 0 compiles no damper)",
            allowed="a number 0..1e12",
            lo=0,
            hi=BIG,
        ),
        _s(
            "damper",
            _str,
            "",
            "relative: the handout's c(v1-v0); axial: projected on the spring",
            ("relative", "axial"),
        ),
        _s("m", _float, "mass units", "mass of every knot (> 0)", allowed="a number 1e-12..1e12", lo=1e-12, hi=BIG),
        _s(
            "l0",
            _float,
            "world units",
            "polyline rest length (> 0)",
            allowed="a number > 0, at most 1e9",
            lo=0,
            hi=FAR,
            lo_open=True,
        ),
        _s(
            "g",
            _vec,
            "units/s²",
            "gravity vector, comma-separated (all zero compiles no gravity)",
            allowed="x,y (polyline) or x,y,z (net), each |g| <= 1e12",
            lo=-BIG,
            hi=BIG,
        ),
        _s(
            "springs",
            _springs,
            "",
            "net spring kinds: structural,shear,bending | none",
            allowed="structural, shear, bending (comma-separated), or none",
        ),
        _s(
            "drag",
            _float,
            "1/s",
            "air drag a = -drag·v (>= 0; 0 compiles none)",
            allowed="a number 0..1e12",
            lo=0,
            hi=BIG,
        ),
        _s(
            "sphere",
            _sphere,
            "world units",
            "a sphere the net rests on: cx,cy,cz,r | none (compiles none)",
            allowed="cx,cy,cz,r (r > 0, each |x| <= 1e9) or none, for a net",
            lo=-FAR,
            hi=FAR,
        ),
        _s(
            "friction",
            _float,
            "",
            "Coulomb friction μ of the sphere contact (>= 0; 0 compiles none)",
            allowed="a number 0..1000",
            lo=0,
            hi=1000,
        ),
        _s("integrator", _str, "", "time-stepping method", INTEGRATORS),
        _s(
            "dt",
            _float,
            "s",
            "time per frame (> 0)",
            allowed="a number of seconds > 0, at most 3600",
            lo=0,
            hi=3600,
            lo_open=True,
        ),
        _s(
            "substeps",
            _substeps,
            "",
            "steps per frame, 1..10000 or auto (fewest inside the method's stability limit)",
            allowed="1..10000 or auto",
            lo=1,
            hi=10000,
        ),
        _s(
            "turns",
            _float,
            "turns/s",
            "rotation rate for motion=rotate (clockwise)",
            allowed="a number, |turns| <= 1e6",
            lo=-1e6,
            hi=1e6,
        ),
        _s(
            "stretch_limit",
            _float,
            "× rest length",
            "a spring longer than this counts as divergence (> 1)",
            allowed="a number > 1, at most 1e12",
            lo=1,
            hi=BIG,
            lo_open=True,
        ),
        _s("precision", _str, "", "float precision of the fields", ("f32", "f64")),
        _s("arch", _str, "", "Taichi backend; auto = CUDA if present, else CPU", ("auto", "cpu", "cuda", "vulkan")),
    )
}
SETTINGS = {
    n: dataclasses.replace(s, compiled="runtime" if n in RUNTIME else "switch" if n in SWITCHES else "structure")
    for n, s in SETTINGS.items()
}

STAR = ((0.0, 80.0), (47.02, -64.72), (-76.08, 24.72), (76.08, 24.72), (-47.02, -64.72), (0.0, 80.0))
