"""The handout's tasks as named presets, each a complete Config with exactly the handout's constants.

Layering: preset, then a TOML file, then command-line settings (each later one wins).
"""

from __future__ import annotations

import sys

from .config import Config
from .settings import ConfigError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

_BASE = Config()  # task 6: star chain, gravity, relative damper, semi-implicit Euler

PRESETS = {
    # Tasks 1-2 draw the star with every point free (the handout's screenshot shows all red).
    "1": dict(motion="static", fixed=(), g=(0.0, 0.0), c=0.0),
    "2": dict(motion="rotate", fixed=(), g=(0.0, 0.0), c=0.0),
    # Task 3: only p0-p1 take part; the other four points are kept and drawn.
    "3": dict(links=1, g=(0.0, 0.0), c=0.0),
    "4": dict(g=(0.0, 0.0), c=0.0),
    "5": dict(c=0.0),
    "6": dict(),
    "7": dict(integrator="heun-seed"),
    # Task 8: the handout gives no constants; the spec's defaults (g scaled to a unit-spaced net).
    "8": dict(scene="net", size=(10, 10), spacing=1.0, height=5.0, fixed="corners", g=(0.0, -9.8, 0.0)),
    # Beyond the handout: Taichi's cloth demo, a 128² cloth dropped on a sphere. Its constants, in ours:
    # k = Y/h (Y = 3e4), an axial dashpot c = 1e4·h, air drag 1/s, unit masses; auto substeps.
    "drape": dict(
        scene="net",
        size=(128, 128),
        spacing=1 / 128,
        height=0.6,
        fixed=(),
        g=(0.0, -9.8, 0.0),
        k=3e4 * 128,
        c=1e4 / 128,
        damper="axial",
        drag=1.0,
        sphere=(0.0, 0.0, 0.0, 0.3),
        friction=0.5,
        substeps="auto",
    ),
}
HANDOUT = ("1", "2", "3", "4", "5", "6", "7", "8")

TASK_TITLES = {
    "1": "Polyline and star",
    "2": "Rotation",
    "3": "One spring",
    "4": "Chain",
    "5": "Gravity",
    "6": "Damper",
    "7": "Heun (the handout's form)",
    "8": "Cloth",
    "drape": "Drape (a large cloth on a sphere)",
}


def preset(task) -> Config:
    task = str(task)
    if task not in PRESETS:
        raise ConfigError(f"--task: {task[:80]!r} is not a task; allowed: {', '.join(PRESETS)}")
    import dataclasses

    cfg = dataclasses.replace(_BASE, task=task, **PRESETS[task])
    cfg.validate()
    return cfg


def read_toml(path) -> dict:
    """The file's settings; one ConfigError line for a missing, unreadable, non-UTF-8 or non-TOML file."""
    from .settings import show

    where = f"--config: {show(path)}"
    try:
        with open(path, "rb") as fh:
            raw = fh.read(1 << 22)
        text = raw.decode("utf-8")
        data = tomllib.loads(text)
    except FileNotFoundError:
        raise ConfigError(f"{where} does not exist; allowed: a TOML file of settings") from None
    except IsADirectoryError:
        raise ConfigError(f"{where} is a folder; allowed: a TOML file of settings") from None
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{where} is not UTF-8 text (byte {exc.object[exc.start]:#04x} at {exc.start}); "
                          "allowed: a UTF-8 TOML file") from None  # fmt: skip
    except OSError as exc:
        raise ConfigError(f"{where} cannot be read ({exc.strerror}); allowed: a readable TOML file") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{where} is not valid TOML ({str(exc)[:80]}); allowed: key = value lines") from None
    if len(raw) >= 1 << 22:
        raise ConfigError(f"{where} is larger than 4 MiB; allowed: a settings file")
    return data


def build(task="6", file=None, settings=None, task_wins=True) -> Config:
    """Preset, overridden by the TOML file, overridden by `settings` (a dict of raw values).

    A file's `task` picks the preset unless `task_wins` (a task given on the command line)."""
    layers = {}
    if file:
        data = read_toml(file)
        file_task = data.pop("task", None)
        if file_task is not None and not task_wins:
            task = str(file_task)
        layers.update(data)
    cfg = preset(task)
    merged = {**layers, **(settings or {})}
    return cfg.with_settings(merged) if merged else cfg


def parse_sets(items) -> dict:
    """`key=value` strings into a dict; a missing '=' is a ConfigError."""
    from .settings import show

    out = {}
    for item in items or ():
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise ConfigError(f"--set: {show(item)} is not key=value; allowed: a setting's name=value, e.g. k=300")
        out[key.strip()] = value.strip()
    return out
