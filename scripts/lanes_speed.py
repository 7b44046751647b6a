"""The lanes' speed figures of the README (Performance): each explicit method on the lanes against its per-knot
stages on a 128² net (the lanes serial and as the flow, the per-knot stages at their better of serial and
parallel). f32 (or f64 with `f64`) on the CPU; best of 5 timed frames after a warm-up, in knot-substeps per
second. Each spring once against both ends: scripts/spring_once.py.

    .venv/bin/python scripts/lanes_speed.py [f64] [size=N] [bytes=B] [METHOD ...]

size=N: an N×N net instead of 128² (the lanes are forced here, whatever work a frame has);
bytes=B: lanes of B bytes instead of one AVX register (32), e.g. bytes=64 for 8 f64 or 16 f32 lanes.
"""

import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")

from sim import build, methods, runtime  # noqa: E402

if __name__ == "__main__":
    from script_args import either, words

    words(__doc__, either(["f64", *methods.METHODS]) + r"|size=\d+|bytes=\d+", "f64|size=N|bytes=B|METHOD")
PRECISION = "f64" if "f64" in sys.argv[1:] else "f32"
runtime.init("cpu", PRECISION)
import taichi as ti  # noqa: E402

from sim.facade.scene import Scene  # noqa: E402
from sim.step import lanes as lanes_module  # noqa: E402
from sim.step import plan as plans  # noqa: E402

OPTIONS = dict(a.split("=", 1) for a in sys.argv[1:] if "=" in a)
SIZE = int(OPTIONS.get("size", 128))
lanes_module.AVX_BYTES = int(OPTIONS.get("bytes", lanes_module.AVX_BYTES))


def rate(sc, frames=5):
    sc.advance(1)
    ti.sync()
    best = float("inf")
    for _ in range(frames):
        start = time.perf_counter()
        sc.advance(1)
        ti.sync()
        best = min(best, time.perf_counter() - start)
    return sc.substeps * sc.n / best


def main(args):
    names = [a for a in args if a in methods.METHODS] or [
        n for n, m in methods.METHODS.items() if m.kind != methods.IMPLICIT
    ]
    for name in names:
        substeps = max(20, 20000 // SIZE**2)  # small nets: enough substeps that a frame's copies do not dominate
        cfg = build("8", settings=dict(size=SIZE, integrator=name, precision=PRECISION, arch="cpu", substeps=substeps))
        serial = rate(Scene(cfg, plans.forced(cfg, plans.LANES, plans.SERIAL)))
        flow = rate(Scene(cfg, plans.forced(cfg, plans.LANES, plans.FLOW)))
        knots = max(rate(Scene(cfg, plans.forced(cfg, plans.KNOTS, s))) for s in (plans.SERIAL, plans.PARALLEL))
        print(
            f"{name:>20} {SIZE}² {PRECISION}, {lanes_module.lanes_for()} lanes: "
            f"lanes serial {serial / 1e6:6.1f} M, flow {flow / 1e6:6.1f} M, per-knot {knots / 1e6:6.1f} M "
            f"knot-substeps/s ({max(serial, flow) / knots:.1f}×)",
            flush=True,
        )


if __name__ == "__main__":
    main(sys.argv[1:])
