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


class Bad(ConfigError):
    """A parser's reason ("is not a number"); with_settings makes it one whole line with what is allowed."""


def show(raw, limit=80):
    """A value as the user wrote it, cut to about `limit` characters."""
    text = repr(raw) if not isinstance(raw, str) else repr(raw)
    return text if len(text) <= limit else text[: limit - 4] + "…" + text[-3:]


def _float(name, raw):
    try:
        val = float(raw)
    except (TypeError, ValueError):
        raise Bad("is not a number") from None
    if isinstance(raw, bool) or not math.isfinite(val):
        raise Bad("is not a finite number")
    return val


def _int(name, raw):
    if isinstance(raw, bool):
        raise Bad("is not a whole number")
    try:
        val = float(raw)
    except (TypeError, ValueError):
        raise Bad("is not a whole number") from None
    if not math.isfinite(val) or val != int(val):
        raise Bad("is not a whole number")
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
    if not isinstance(raw, str | list | tuple):
        raise Bad("is not a list of points")
    rows = _items(raw, ";") if isinstance(raw, str) else list(raw)
    pts = []
    for row in rows:
        xy = _vec(name, row)
        if len(xy) != 2:
            raise Bad(f"has point {show(row, 30)}, which is not two numbers x,y")
        pts.append(xy)
    return tuple(pts)


def _indices(name, raw):
    if isinstance(raw, str) and raw.strip().lower() in ("none", ""):
        return ()
    if isinstance(raw, str) and raw.strip().lower() == "corners":
        return "corners"
    return tuple(_int(name, s) for s in _items(raw))


def _size(name, raw):
    if isinstance(raw, bool):
        raise Bad("is not N or ROWSxCOLS")
    parts = _items(raw.replace("x", ","), ",") if isinstance(raw, str) else _items(raw)
    dims = tuple(_int(name, s) for s in parts)
    if len(dims) == 1:
        dims = dims * 2
    if len(dims) != 2:
        raise Bad("is not N or ROWSxCOLS")
    return dims


def _sphere(name, raw):
    if isinstance(raw, str) and raw.strip().lower() in ("none", ""):
        return ()
    vals = _vec(name, raw)
    if len(vals) != 4 or vals[3] <= 0:
        raise Bad("is not cx,cy,cz,r with r > 0")
    return vals


def _substeps(name, raw):
    if isinstance(raw, str) and raw.strip().lower() == "auto":
        return "auto"
    return _int(name, raw)


def _str(name, raw):
    if not isinstance(raw, str):
        raise Bad("is not a word")
    return raw.strip().lower()


def _springs(name, raw):
    if isinstance(raw, str) and raw.strip().lower() == "none":
        return ()
    kinds = tuple(_str(name, s) for s in _items(raw))
    for kind in kinds:
        if kind not in SPRING_KINDS:
            raise Bad(f"holds {kind!r}, which is not a spring kind")
    return tuple(k for k in SPRING_KINDS if k in kinds)  # canonical order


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
    friction: float = 0.0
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
                raise ConfigError(f"unknown setting {show(key)}; allowed: {', '.join(SETTINGS)}")
            s = SETTINGS[key]
            try:
                val = s.parse(key, raw)
            except Bad as exc:
                raise ConfigError(f"setting {key}: {show(raw)} {exc}; allowed: {s.says}") from None
            if s.choices and val not in s.choices:
                raise ConfigError(f"setting {key}: {show(raw)} is not allowed; allowed: {s.says}")
            changes[key] = val
        cfg = dataclasses.replace(self, **changes)
        if "scene" in changes and "g" not in changes and len(cfg.g) != cfg.dim:
            raise ConfigError(
                f"setting scene: {cfg.scene!r} needs a {cfg.dim}-component g and task {self.task}'s g is "
                f"{format_value(cfg.g)}; allowed: give g too, e.g. --set g={'0,-9.8,0' if cfg.dim == 3 else '0,-980'}"
            )
        cfg.validate()
        return cfg

    def validate(self):
        def bad(name, why=None):
            s = SETTINGS[name]
            value = format_value(getattr(self, name))
            raise ConfigError(f"setting {name}: {show(value)} {why or 'is out of range'}; allowed: {s.says}")

        for s in SETTINGS.values():
            if s.lo is None and s.hi is None:
                continue
            value = getattr(self, s.name)
            if s.name == "substeps" and value == "auto":
                continue
            numbers = [c for p in value for c in p] if s.name == "points" else _flat(value)
            if not all(s.allows(x) for x in numbers):
                bad(s.name)
        if self.sphere and self.scene != "net":
            bad("sphere", "is for a net (3D)")
        if len(self.g) != self.dim:
            bad("g", f"has {len(self.g)} components, and a {self.scene} needs {self.dim}")
        if self.scene != "net":
            if not 1 <= len(self.points) <= 100000:
                bad("points", f"holds {len(self.points)} points")
            if not -1 <= self.links <= len(self.points) - 1:
                raise ConfigError(
                    f"setting links: {self.links} is out of range; allowed: -1 (every segment) or "
                    f"0..{len(self.points) - 1} (springs from point 0)"
                )
        if self.fixed == "corners" and self.scene != "net":
            raise ConfigError("setting fixed: 'corners' is for a net; allowed: knot indices i,j,... or none")
        for i in self.fixed_indices:
            if not 0 <= i < self.knots:
                raise ConfigError(f"setting fixed: knot {i} does not exist; allowed: 0..{self.knots - 1} or none")

    def structure(self):
        """What a compiled scene depends on: this config with its runtime values blanked and its switches reduced
        to on/off, as the registry declares them (so a new drag value reuses the compiled scene)."""
        base, changes = Config(), {}
        for s in SETTINGS.values():
            value = getattr(self, s.name)
            if s.compiled == "runtime":
                changes[s.name] = getattr(base, s.name)
            elif s.compiled == "switch":
                if s.name == "sphere":
                    changes[s.name] = (0.0, 0.0, 0.0, 1.0) if value else ()
                elif isinstance(value, tuple):
                    changes[s.name] = tuple(float(v != 0) for v in value)
                else:
                    changes[s.name] = float(value > 0)
        return dataclasses.replace(self, **changes)


def _flat(value):
    return list(value) if isinstance(value, tuple) else [value]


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
