"""biyon from Python: `biyon.run(task=8, integrator="rk4", frames=120, **settings)` runs a scene headless and returns a
Run (trace's arrays, the replay page inline in Jupyter). The code lives in app/api.py; this package only names it."""

from app.api import ConfigError, Diverged, Run, run

__all__ = ["ConfigError", "Diverged", "Run", "run"]
