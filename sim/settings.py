"""Every setting of a scene: its type, unit, default, parser and check.

One registry serves `--set key=value`, TOML files, presets and `--help`, so a setting is described once.
Bad input raises ConfigError with one line: which setting, which value, what is allowed.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

INTEGRATORS = ("explicit-euler", "semi-implicit-euler", "heun-seed", "heun", "midpoint", "rk4", "backward-euler")
SPRING_KINDS = ("structural", "shear", "bending")


class ConfigError(ValueError):
    """A bad setting; str() is the one line shown to the user."""


def _float(name, raw):
    try:
        val = float(raw)
    except (TypeError, ValueError):
        raise ConfigError(f"setting {name}: {raw!r} is not a number") from None
    if isinstance(raw, bool) or not math.isfinite(val):
        raise ConfigError(f"setting {name}: {raw!r} is not a finite number")
    return val


def _int(name, raw):
    if isinstance(raw, bool):
        raise ConfigError(f"setting {name}: {raw!r} is not a whole number")
    try:
        val = float(raw)
    except (TypeError, ValueError):
        raise ConfigError(f"setting {name}: {raw!r} is not a whole number") from None
    if not math.isfinite(val) or val != int(val):
        raise ConfigError(f"setting {name}: {raw!r} is not a whole number")
    return int(val)


def _items(raw, sep=","):
    if isinstance(raw, str):
        return [s.strip() for s in raw.split(sep) if s.strip()]
    if isinstance(raw, (list, tuple)):
        return list(raw)
    return [raw]


def _vec(name, raw):
    return tuple(_float(name, s) for s in _items(raw))


def _points(name, raw):
    rows = _items(raw, ";") if isinstance(raw, str) else list(raw)
    pts = []
    for row in rows:
        xy = _vec(name, row)
        if len(xy) != 2:
            raise ConfigError(f"setting {name}: point {row!r} needs two numbers x,y (points=x,y;x,y;...)")
        pts.append(xy)
    return tuple(pts)


def _indices(name, raw):
    if isinstance(raw, str) and raw.strip().lower() in ("none", ""):
        return ()
    if isinstance(raw, str) and raw.strip().lower() == "corners":
        return "corners"
    return tuple(_int(name, s) for s in _items(raw))


def _size(name, raw):
    parts = _items(raw.replace("x", ","), ",") if isinstance(raw, str) else _items(raw)
    dims = tuple(_int(name, s) for s in parts)
    if len(dims) == 1:
        dims = dims * 2
    if len(dims) != 2:
        raise ConfigError(f"setting {name}: {raw!r} must be N or ROWSxCOLS")
    return dims


def _sphere(name, raw):
    if isinstance(raw, str) and raw.strip().lower() in ("none", ""):
        return ()
    vals = _vec(name, raw)
    if len(vals) != 4 or vals[3] <= 0:
        raise ConfigError(f"setting {name}: {raw!r} must be cx,cy,cz,r with r > 0, or none")
    return vals


def _substeps(name, raw):
    if isinstance(raw, str) and raw.strip().lower() == "auto":
        return "auto"
    return _int(name, raw)


def _str(name, raw):
    if not isinstance(raw, str):
        raise ConfigError(f"setting {name}: {raw!r} is not a word")
    return raw.strip().lower()


def _springs(name, raw):
    if isinstance(raw, str) and raw.strip().lower() == "none":
        return ()
    kinds = tuple(_str(name, s) for s in _items(raw))
    for kind in kinds:
        if kind not in SPRING_KINDS:
            allowed = ", ".join(SPRING_KINDS)
            raise ConfigError(f"setting {name}: {kind!r} is not a spring kind; allowed: {allowed}, none")
    return tuple(k for k in SPRING_KINDS if k in kinds)  # canonical order


@dataclass(frozen=True)
class Setting:
    name: str
    parse: object
    unit: str
    help: str
    choices: tuple = ()


def _s(name, parse, unit, text, choices=()):
    return Setting(name, parse, unit, text, choices)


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
        _s("points", _points, "world units", "polyline start positions, points=x,y;x,y;..."),
        _s(
            "links",
            _int,
            "",
            "polyline springs from point 0 (-1: every segment; task 3: 1); points past the last spring stay put",
        ),
        _s("size", _size, "knots", "net size N or ROWSxCOLS (2..1024 each)"),
        _s("spacing", _float, "world units", "net spacing h; rest lengths h, sqrt(2)h, 2h follow it"),
        _s("height", _float, "world units", "net start height y"),
        _s("fixed", _indices, "knot indices", "pinned knots: i,j,... | none | corners (net, row-major i*nj+j)"),
        _s("k", _float, "N/unit", "spring stiffness (>= 0)"),
        _s("c", _float, "N·s/unit", "damper coefficient (>= 0; 0 compiles no damper)"),
        _s(
            "damper",
            _str,
            "",
            "relative: the handout's c(v1-v0); axial: projected on the spring",
            ("relative", "axial"),
        ),
        _s("m", _float, "mass units", "mass of every knot (> 0)"),
        _s("l0", _float, "world units", "polyline rest length (> 0)"),
        _s("g", _vec, "units/s²", "gravity vector, comma-separated (all zero compiles no gravity)"),
        _s("springs", _springs, "", "net spring kinds: structural,shear,bending | none"),
        _s("drag", _float, "1/s", "air drag a = -drag·v (>= 0; 0 compiles none)"),
        _s("sphere", _sphere, "world units", "a sphere the net rests on: cx,cy,cz,r | none (compiles none)"),
        _s("integrator", _str, "", "time-stepping method", INTEGRATORS),
        _s("dt", _float, "s", "time per frame (> 0)"),
        _s("substeps", _substeps, "", "steps per frame, 1..10000 or auto (fewest inside the method's stability limit)"),
        _s("turns", _float, "turns/s", "rotation rate for motion=rotate (clockwise)"),
        _s("stretch_limit", _float, "× rest length", "a spring longer than this counts as divergence (> 1)"),
        _s("precision", _str, "", "float precision of the fields", ("f32", "f64")),
        _s("arch", _str, "", "Taichi backend; auto = CUDA if present, else CPU", ("auto", "cpu", "cuda", "vulkan")),
    )
}

STAR = ((0.0, 80.0), (47.02, -64.72), (-76.08, 24.72), (76.08, 24.72), (-47.02, -64.72), (0.0, 80.0))


@dataclass(frozen=True)
class Config:
    """A whole scene. Defaults are task 6 (the handout's damped chain); presets override."""

    task: str = "6"
    scene: str = "polyline"
    motion: str = "physics"
    points: tuple = STAR
    links: int = -1
    size: tuple = (10, 10)
    spacing: float = 1.0
    height: float = 5.0
    fixed: object = (0,)
    k: float = 300.0
    c: float = 5.0
    damper: str = "relative"
    m: float = 1.0
    l0: float = 30.0
    g: tuple = (0.0, -980.0)
    springs: tuple = SPRING_KINDS
    drag: float = 0.0
    sphere: tuple = ()
    integrator: str = "semi-implicit-euler"
    dt: float = 1.0 / 60.0
    substeps: object = 1
    turns: float = 1.0
    stretch_limit: float = 10.0
    precision: str = "f32"
    arch: str = "auto"

    # ---- derived facts -------------------------------------------------------------------------------
    @property
    def dim(self):
        return 3 if self.scene == "net" else 2

    @property
    def knots(self):
        return self.size[0] * self.size[1] if self.scene == "net" else len(self.points)

    @property
    def active(self):
        """Knots that take part in the physics (the rest are drawn and dragged only)."""
        if self.scene == "net":
            return self.knots
        return self.knots if self.links < 0 else self.links + 1

    @property
    def fixed_indices(self):
        if self.fixed == "corners":
            ni, nj = self.size
            return tuple(sorted({0, nj - 1, (ni - 1) * nj, ni * nj - 1}))
        return tuple(self.fixed)

    @property
    def gravity(self):
        return any(v != 0.0 for v in self.g)

    @property
    def damped(self):
        return self.c > 0.0

    # ---- building ------------------------------------------------------------------------------------
    def with_settings(self, values: dict) -> Config:
        """A copy with raw values (strings from the CLI or TOML values) parsed and checked."""
        changes = {}
        for key, raw in values.items():
            if key not in SETTINGS:
                raise ConfigError(f"unknown setting {key!r}; allowed: {', '.join(SETTINGS)}")
            s = SETTINGS[key]
            val = s.parse(key, raw)
            if s.choices and val not in s.choices:
                raise ConfigError(f"setting {key}: {val!r} is not allowed; allowed: {', '.join(s.choices)}")
            changes[key] = val
        cfg = dataclasses.replace(self, **changes)
        cfg.validate()
        return cfg

    def validate(self):
        def bad(name, why):
            raise ConfigError(f"setting {name}: {getattr(self, name)!r} {why}")

        if self.m <= 0:
            bad("m", "must be > 0")
        if self.k < 0:
            bad("k", "must be >= 0")
        if self.c < 0:
            bad("c", "must be >= 0")
        if self.dt <= 0:
            bad("dt", "must be > 0")
        if self.l0 <= 0:
            bad("l0", "must be > 0")
        if self.spacing <= 0:
            bad("spacing", "must be > 0")
        if self.drag < 0:
            bad("drag", "must be >= 0")
        if self.sphere and self.scene != "net":
            bad("sphere", "is for a net (3D)")
        if self.stretch_limit <= 1:
            bad("stretch_limit", "must be > 1")
        if self.substeps != "auto" and not 1 <= self.substeps <= 10000:
            bad("substeps", "must be 1..10000 or auto")
        if len(self.g) != self.dim:
            bad("g", f"needs {self.dim} components for a {self.scene}")
        if self.scene == "net":
            if not all(2 <= n <= 1024 for n in self.size):
                bad("size", "must be 2..1024 knots along each side")
        else:
            if not 1 <= len(self.points) <= 100000:
                bad("points", "must hold 1..100000 points")
            if not -1 <= self.links <= len(self.points) - 1:
                bad("links", f"must be -1..{len(self.points) - 1} (springs from point 0)")
        if self.fixed == "corners" and self.scene != "net":
            bad("fixed", "'corners' is for a net; give indices")
        for i in self.fixed_indices:
            if not 0 <= i < self.knots:
                raise ConfigError(f"setting fixed: knot {i} does not exist; allowed: 0..{self.knots - 1}")

    def structure(self):
        """What a compiled scene depends on: this config with its runtime constants blanked out."""
        return dataclasses.replace(
            self,
            k=0.0,
            c=float(self.c > 0),
            m=1.0,
            g=tuple(float(v != 0) for v in self.g),
            dt=1.0,
            substeps=1,
            l0=1.0,
            stretch_limit=2.0,
        )


def help_table():
    """Lines for --help and the README: name, unit, default, meaning."""
    base = Config()
    rows = []
    for s in SETTINGS.values():
        default = getattr(base, s.name)
        choice = f" [{'|'.join(s.choices)}]" if s.choices else ""
        unit = f" ({s.unit})" if s.unit else ""
        rows.append(f"  {s.name:<14}{s.help}{choice}{unit}; task-6 default {format_value(default)}")
    return "\n".join(rows)


def format_value(val):
    if isinstance(val, tuple) and val and isinstance(val[0], tuple):
        return ";".join(",".join(f"{c:g}" for c in p) for p in val)
    if isinstance(val, tuple):
        return ",".join(f"{c:g}" if isinstance(c, float) else str(c) for c in val) or "none"
    if isinstance(val, float):
        return f"{val:g}"
    return str(val)
