"""`biyon bench`: throughput of the net and the drape against a NumPy step and Taichi's own cloth example.

Every measurement runs in a child process of its own (clean compile times and peak memory): f32, the median of
5 timed runs after a warm-up, Taichi synchronised, compile time reported apart. Taichi's example
(examples/ggui_examples/mass_spring_3d_ggui.py inside the installed taichi) is imported with its ti.init pointed at
the same backend and its substep kernel run with the GUI left out; none of its code is in this repository.
"""

import json
import os
import statistics
import subprocess
import sys
import time

from .cli import UsageError
from .files import atomic_path

SIZES = (10, 32, 64, 128, 256)
RUNS = 5
MIN_RUN_S = 0.2  # each timed run lasts at least this long


def add_parser(sub):
    p = sub.add_parser(
        "bench",
        help="throughput against NumPy and Taichi's cloth example",
        description="Substeps per second of the net and the drape (f32), side by side with a NumPy "
        "step and Taichi's own cloth example on the same machine.",
    )
    p.add_argument(
        "--sizes",
        help=f"net sizes n (n×n knots), comma-separated (default {','.join(map(str, SIZES))}; the drape: 128)",
    )
    p.add_argument("--scene", choices=("net", "drape"), help="only this scene")
    p.add_argument("--json", metavar="FILE", help="write the rows as JSON")
    p.set_defaults(run=run)


def plan(args):
    sizes = SIZES
    if args.sizes:
        try:
            sizes = tuple(int(s) for s in args.sizes.split(","))
        except ValueError:
            raise UsageError(f"--sizes: {args.sizes!r} must be whole numbers, e.g. 10,128") from None
        if not all(2 <= s <= 1024 for s in sizes):
            raise UsageError(f"--sizes: {args.sizes!r} must be 2..1024 each")
    from sim.runtime import cuda_present

    arches = ["cpu"] + (["cuda"] if cuda_present() else [])
    jobs = []
    for arch in arches:
        if args.scene in (None, "net"):
            jobs += [(impl, "net", n, arch) for n in sizes for impl in ("biyon", "numpy")]
        if args.scene in (None, "drape"):
            drape = [n for n in sizes if n == 128] if args.sizes else [128]
            jobs += [(impl, "drape", n, arch) for n in drape for impl in ("biyon", "numpy", "taichi-example")]
    return [j for j in jobs if not (j[0] == "numpy" and j[3] != "cpu")]


def run(args):
    jobs = plan(args)
    rows = []
    for impl, scene, n, arch in jobs:
        row = _child(impl, scene, n, arch)
        rows.append(row)
        print(_line(row), file=sys.stderr, flush=True)
    print(_table(rows))
    if args.json:
        with atomic_path(args.json) as tmp, open(tmp, "w") as fh:
            json.dump(rows, fh, indent=1)
    return 0


def _child(impl, scene, n, arch):
    code = f"from app.bench import worker; worker({impl!r}, {scene!r}, {n}, {arch!r})"
    env = dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=900)
    for line in reversed(proc.stdout.splitlines()):
        if line.startswith("{"):
            return json.loads(line)
    tail = (proc.stderr.strip().splitlines() or ["no output"])[-1]
    return dict(
        impl=impl,
        scene=scene,
        n=n,
        arch=arch,
        substeps_per_s=None,
        knot_substeps_per_s=None,
        compile_s=None,
        peak_mem_mb=None,
        error=tail[:200],
    )


def _timed(step, substeps_per_call, sync):
    """Median substeps/s over RUNS runs of at least MIN_RUN_S each, after one warm-up call."""
    calls, took = 1, 0.0
    while took < MIN_RUN_S:
        calls *= 2
        start = time.perf_counter()
        for _ in range(calls):
            step()
        sync()
        took = time.perf_counter() - start
    rates = []
    for _ in range(RUNS):
        start = time.perf_counter()
        for _ in range(calls):
            step()
        sync()
        rates.append(calls * substeps_per_call / (time.perf_counter() - start))
    return statistics.median(rates)


def worker(impl, scene, n, arch):
    """Measure one row in this (child) process and print it as JSON."""
    import resource

    from sim import build

    cfg = build("8" if scene == "net" else "drape", settings={"size": n, "precision": "f32", "arch": arch})
    if scene == "drape":
        cfg = cfg.with_settings({"spacing": 1 / n, "k": 3e4 * n, "c": 1e4 / n})
    frame = cfg.substeps if cfg.substeps != "auto" else 100  # substeps per 1/60 s frame
    h = 1 / 60 / frame
    compile_s = 0.0
    if impl == "numpy":
        from sim.numpy_net import NumpyNet

        net = NumpyNet(cfg)
        rate = _timed(lambda: net.step(h), 1, lambda: None)
    elif impl == "biyon":
        import taichi as ti

        from sim.scene import Scene

        sc = Scene(cfg)
        per_call = max(frame, min(1000, 20000 // (n * n)))  # at least a whole frame, as the window runs it
        sc.substeps, sc.dt = per_call, h * per_call
        start = time.perf_counter()
        sc.advance(1)
        ti.sync()
        first = time.perf_counter() - start
        start = time.perf_counter()
        sc.advance(1)
        ti.sync()
        compile_s = max(0.0, first - (time.perf_counter() - start))
        rate = _timed(lambda: sc.advance(1), per_call, ti.sync)
    else:
        rate, compile_s = _taichi_example(arch)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(
        json.dumps(
            dict(
                impl=impl,
                scene=scene,
                n=n,
                arch=arch,
                substeps_per_s=rate,
                knot_substeps_per_s=rate * n * n,
                compile_s=compile_s,
                peak_mem_mb=peak,
            )
        )
    )


def _taichi_example(arch):
    """Import Taichi's cloth example with its ti.init pointed at `arch`; time its substep() (GUI left out)."""
    import importlib.util

    import taichi as ti

    path = os.path.join(os.path.dirname(ti.__file__), "examples", "ggui_examples", "mass_spring_3d_ggui.py")
    real_init = ti.init
    ti.init = lambda *a, **k: real_init(arch=getattr(ti, arch), log_level=ti.WARN)  # it asks for Vulkan/CUDA
    try:
        spec = importlib.util.spec_from_file_location("taichi_cloth_example", path)
        example = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(example)  # module level: fields and offsets; main() is not called
    finally:
        ti.init = real_init
    example.initialize_mass_points()
    start = time.perf_counter()
    example.substep()
    ti.sync()
    first = time.perf_counter() - start
    start = time.perf_counter()
    example.substep()
    ti.sync()
    compile_s = max(0.0, first - (time.perf_counter() - start))
    return _timed(example.substep, 1, ti.sync), compile_s


def _line(row):
    if row.get("error"):
        return f"{row['impl']:<15} {row['scene']:<6} {row['n']:>4}² {row['arch']:<5} failed: {row['error']}"
    return (
        f"{row['impl']:<15} {row['scene']:<6} {row['n']:>4}² {row['arch']:<5} "
        f"{row['substeps_per_s']:>12,.0f} substeps/s {row['knot_substeps_per_s']:>14,.0f} knot-substeps/s "
        f"compile {row['compile_s']:.2f} s, peak {row['peak_mem_mb']:.0f} MB"
    )


def _table(rows):
    lines = ["impl            scene     n   arch      substeps/s   knot-substeps/s  compile_s  peak_MB"]
    for r in rows:
        if r.get("error"):
            lines.append(f"{r['impl']:<15} {r['scene']:<6} {r['n']:>4}  {r['arch']:<5} failed: {r['error']}")
            continue
        lines.append(
            f"{r['impl']:<15} {r['scene']:<6} {r['n']:>4}  {r['arch']:<5} {r['substeps_per_s']:>12,.0f} "
            f"{r['knot_substeps_per_s']:>17,.0f} {r['compile_s']:>10.2f} {r['peak_mem_mb']:>8.0f}"
        )
    return "\n".join(lines)
