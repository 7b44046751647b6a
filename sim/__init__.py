"""biyon's physics: the handout's mass-spring tasks as Taichi scenes (no window code here)."""

import os

# Taichi prints a banner to stdout on import; machine-readable output never goes to stdout anyway.
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")

from .frontend import quick_taichi_import  # noqa: E402

quick_taichi_import()  # Taichi's import, whoever asks for it first, without its slow class test (sim/frontend.py)

from .setup.config import Config  # noqa: E402
from .setup.presets import HANDOUT, PRESETS, TASK_TITLES, build, parse_sets, preset  # noqa: E402
from .setup.settings import INTEGRATORS, ConfigError  # noqa: E402

__all__ = [
    "HANDOUT",
    "PRESETS",
    "TASK_TITLES",
    "build",
    "parse_sets",
    "preset",
    "INTEGRATORS",
    "Config",
    "ConfigError",
]
