"""The one loop that drives a scene for a trace, a renderer, a window or a test: the viewer is passed in."""

from __future__ import annotations

from ..theory import stability


class Diverged(RuntimeError):
    """The run blew up; str() is one line naming the method, dt and the stability estimate."""


def divergence_message(scene, why):
    cfg = scene.cfg
    est = getattr(scene, "last_estimate", None) or stability.estimate_bound(cfg)
    if est.stable_dt == 0:
        limit_text = "never stable without damping"
    else:
        limit_text = f"this method's limit h = {est.stable_dt:.3g} s"
    source = "the meter at the last measured state" if est.source == "lanczos" else "the cheap bound"
    return (
        f"diverged at t={scene.time:.4g} s (frame {scene.frame}): {why}; integrator {cfg.integrator}, "
        f"dt={cfg.dt:.6g} s with {scene.substeps} substep(s) (h={scene.h:.4g} s); "
        f"estimated h·ω_max = {scene.h * est.omega_max:.3g} ({source}) against {limit_text}"
    )


def check(scene):
    """Raise Diverged if a coordinate is not finite or a spring is stretched past the limit."""
    finite, stretch = scene.health()
    if not finite:
        raise Diverged(divergence_message(scene, "a coordinate became NaN/Inf"))
    if stretch > scene.cfg.stretch_limit:
        raise Diverged(
            divergence_message(
                scene, f"a spring stretched {stretch:.3g}× its rest length (stretch_limit {scene.cfg.stretch_limit:g})"
            )
        )


def simulate(scene, frames, on_frame=None):
    """Advance `frames` frames; on_frame(scene) is called after the start state and after every frame."""
    if on_frame:
        on_frame(scene)
    for _ in range(frames):
        scene.advance(1)
        check(scene)
        if on_frame:
            on_frame(scene)
