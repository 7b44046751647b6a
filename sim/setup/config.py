"""The Config: a whole scene's settings, checked as a whole (sim/setup/settings.py describes each one)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from .. import methods
from .settings import SETTINGS, SPRING_KINDS, STAR, Bad, ConfigError, show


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
    def method(self):
        """The integrator's registry record (methods.py): code branches on its kind, not on the name."""
        return methods.get(self.integrator)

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
