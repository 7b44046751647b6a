"""`biyon trace`: run a scene with no window and write its trajectory as .npz."""

import argparse
import sys

import numpy as np

from .args import SETTINGS_EPILOG, UsageError, add_scene_args, scene_config
from .files.paths import check_file
from .files.staging import atomic_path


def add_parser(sub):
    p = sub.add_parser(
        "trace",
        help="run a scene headless and write t, x, v, fixed, energy and the stability meter to .npz",
        description="Run a scene with no window and write t (F+1,), x and v (F+1, P, D), fixed (P,), "
        "energy (F+1,) (kinetic + spring + gravity potential), substeps (F+1,), and the stability meter every "
        "--meter-every frames: meter_frames (M,), the frames it ran at, with omega_max and stable_dt (M,) there. "
        "With substeps=auto each frame's substeps follow the meter's latest estimate. "
        "Net knots are row-major, index i*nj + j. scene: the facts `biyon replay` draws the run with (JSON).",
        epilog=SETTINGS_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_scene_args(p)
    p.add_argument("--frames", type=int, default=60, help="frames to run (default 60)")
    p.add_argument(
        "--meter-every",
        type=int,
        default=METER_EVERY,
        metavar="N",
        help=f"run the stability meter at frame 0 and every N frames (default {METER_EVERY}; 1: every frame)",
    )
    p.add_argument("--out", required=True, metavar="FILE.npz", help="output file")
    p.set_defaults(run=run)


METER_EVERY = 60  # once a simulated second at the handout's dt: the meter costs tens of frames' physics


def record(scene, frames, meter_every=METER_EVERY, keep_diverged=False):
    """Run `frames` frames; returns the arrays that trace writes. The meter runs at frame 0 and every
    `meter_every` frames after; substeps=auto re-plans from its latest estimate. A divergence raises Diverged,
    or with keep_diverged the arrays end at the last good frame and `diverged` holds the one-line message."""
    from sim.facade.run import Diverged, simulate

    t, xs, vs, energy, substeps, meter = [], [], [], [], [], []

    def on_frame(sc):
        x, v = sc.state()
        t.append(sc.time)
        xs.append(x)
        vs.append(v)
        energy.append(sc.energy())
        if sc.frame % meter_every == 0:
            est = sc.replan()  # the meter at this frame's state; substeps=auto re-plans the next frames'
            meter.append((sc.frame, est.omega_max, est.stable_dt))
        substeps.append(sc.substeps)

    diverged = None
    try:
        simulate(scene, frames, on_frame)
    except Diverged as exc:
        if not keep_diverged:
            raise
        diverged = str(exc)
    at, omega, stable = (np.array(col) for col in zip(*meter, strict=True))
    from .replay.pack import facts_json

    extra = {"diverged": np.array(diverged)} if diverged else {}
    return dict(
        **extra,
        t=np.array(t),
        x=np.stack(xs),
        v=np.stack(vs),
        fixed=scene.pinned(),
        energy=np.array(energy),
        substeps=np.array(substeps, np.int32),
        meter_frames=at.astype(np.int32),
        omega_max=omega,
        stable_dt=stable,
        scene=np.array(facts_json(scene.cfg)),  # what `biyon replay` draws: the task, its lines, its sphere
    )


def check_counts(frames, meter_every):
    """The run's length and the meter's spacing, checked (the CLI's and the Python API's one-line messages)."""
    if frames < 0:
        raise UsageError(f"--frames: {frames} must be >= 0; allowed: 0..1000000")
    if frames > 1_000_000:
        raise UsageError(f"--frames: {frames} is too many; allowed: 0..1000000")
    if not 1 <= meter_every <= 1_000_000:
        raise UsageError(f"--meter-every: {meter_every} is out of range; allowed: 1..1000000 frames")


def run(args):
    from sim.facade.scene import Scene

    check_counts(args.frames, args.meter_every)
    out = check_file(args.out, "--out", (".npz",))
    cfg = scene_config(args)
    scene = Scene(cfg)
    data = record(scene, args.frames, args.meter_every)
    with atomic_path(out) as tmp:
        with open(tmp, "wb") as fh:
            np.savez(fh, **data)
    print(f"biyon trace: wrote {out}; {scene.plan.line()}", file=sys.stderr)  # one line, after success
    return 0
