"""`biyon trace`: run a scene with no window and write its trajectory as .npz."""

import argparse

import numpy as np

from .args import SETTINGS_EPILOG, UsageError, add_scene_args, scene_config
from .files import atomic_path, check_file


def add_parser(sub):
    p = sub.add_parser(
        "trace",
        help="run a scene headless and write t, x, v, fixed, energy and the stability meter to .npz",
        description="Run a scene with no window and write t (F+1,), x and v (F+1, P, D), fixed (P,), "
        "energy (F+1,) (kinetic + spring + gravity potential), and the stability meter of each frame: omega_max, "
        "stable_dt and substeps (F+1,). Net knots are row-major, index i*nj + j.",
        epilog=SETTINGS_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_scene_args(p)
    p.add_argument("--frames", type=int, default=60, help="frames to run (default 60)")
    p.add_argument("--out", required=True, metavar="FILE.npz", help="output file")
    p.set_defaults(run=run)


def record(scene, frames):
    """Run `frames` frames; returns the arrays that trace writes."""
    from sim.run import simulate

    t, xs, vs, energy, meter = [], [], [], [], []

    def on_frame(sc):
        x, v = sc.state()
        t.append(sc.time)
        xs.append(x)
        vs.append(v)
        energy.append(sc.energy())
        est = sc.replan()  # the meter at this frame's state; substeps=auto re-plans the next frame's substeps
        meter.append((est.omega_max, est.stable_dt, sc.substeps))

    simulate(scene, frames, on_frame)
    omega, stable, substeps = (np.array(col) for col in zip(*meter, strict=True))
    return dict(
        t=np.array(t),
        x=np.stack(xs),
        v=np.stack(vs),
        fixed=scene.pinned(),
        energy=np.array(energy),
        omega_max=omega,
        stable_dt=stable,
        substeps=substeps.astype(np.int32),
    )


def run(args):
    from sim.scene import Scene

    if args.frames < 0:
        raise UsageError(f"--frames: {args.frames} must be >= 0; allowed: 0..1000000")
    if args.frames > 1_000_000:
        raise UsageError(f"--frames: {args.frames} is too many; allowed: 0..1000000")
    out = check_file(args.out, "--out", (".npz",))
    cfg = scene_config(args)
    data = record(Scene(cfg), args.frames)
    with atomic_path(out) as tmp:
        with open(tmp, "wb") as fh:
            np.savez(fh, **data)
    return 0
