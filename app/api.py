"""The Python API for notebooks and scripts, re-exported as the `biyon` package:

    import biyon
    run = biyon.run(task=8, integrator="rk4", frames=120, k=500)
    run.x, run.energy, run.stable_dt      # NumPy arrays, exactly `biyon trace`'s
    run                                   # in Jupyter: the replay page inline (_repr_html_)

The settings are the command line's (`--set key=value`, `--config FILE.toml`), built and checked by the same code
(app/args.py's scene_config); bad ones raise ConfigError whose message is the CLI's one line. A run that blows up
raises Diverged, as `biyon trace` exits 3.
"""

import argparse
import html

from sim.facade.run import Diverged
from sim.setup.settings import ConfigError

from .args import scene_config
from .trace import METER_EVERY, check_counts, record

__all__ = ["ConfigError", "Diverged", "Run", "run"]

ARRAYS = ("t", "x", "v", "fixed", "energy", "substeps", "meter_frames", "omega_max", "stable_dt")


def _text(value):
    """A Python value as the command line writes it: a tuple or list joined by commas, anything else as str."""
    if isinstance(value, list | tuple):
        return ",".join(_text(v) for v in value)
    return str(value)


def run(task=6, integrator=None, frames=60, *, meter_every=METER_EVERY, config=None, **settings):
    """Run a handout task (1..8, or "drape") headless and return its Run: `biyon trace --task TASK --frames
    FRAMES [--integrator I] [--config FILE] --set key=value ...`. Any setting is a keyword (k=500,
    g=(0, -9.8, 0), substeps="auto", precision="f64"); a process keeps one precision (Taichi's rule)."""
    from sim.facade.scene import Scene

    for name, value in (("frames", frames), ("meter_every", meter_every)):
        if isinstance(value, bool) or not isinstance(value, int):
            flag = "--" + name.replace("_", "-")
            raise ConfigError(f"{flag}: {_text(value)[:40]!r} is not a whole number; allowed: a whole number, e.g. 60")
    check_counts(frames, meter_every)
    if integrator is not None:
        settings["integrator"] = integrator
    args = argparse.Namespace(
        task=None if task is None else str(task),
        integrator=None,
        config=config,
        set=[f"{key}={_text(value)}" for key, value in settings.items()],
        **{flag: None for flag in ("dt", "substeps", "precision", "arch")},
    )
    cfg = scene_config(args)
    scene = Scene(cfg)
    try:
        data = record(scene, frames, meter_every)
    finally:
        scene.destroy()
    return Run(cfg, data)


class Run:
    """One run: the arrays of `biyon trace` as attributes (t, x, v, fixed, energy, substeps, meter_frames,
    omega_max, stable_dt; `arrays` holds them all), its Config, and its replay page (html(), _repr_html_)."""

    def __init__(self, config, arrays):
        self.config = config
        self.arrays = dict(arrays)
        for name in ARRAYS:
            setattr(self, name, self.arrays[name])

    def html(self):
        """The self-contained replay page, as `biyon render --format html` writes it."""
        from .replay.pack import scene_facts
        from .replay.page import render

        return render(scene_facts(self.config), [(self.config.integrator, self.arrays)])

    def _repr_html_(self):
        # an iframe keeps the page's script and element ids apart from the notebook's and from other runs' pages
        return (
            f"<iframe srcdoc=\"{html.escape(self.html(), quote=True)}\" style='width:100%;height:620px;border:0'"
            " sandbox='allow-scripts'></iframe>"
        )

    def __repr__(self):
        c = self.config
        return f"<biyon.Run task {c.task}, {c.integrator}, {len(self.t) - 1} frames, dt={c.dt:.6g} s>"
