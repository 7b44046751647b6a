"""`biyon bench`: throughput of the net and the drape against a NumPy step and Taichi's own cloth example.

Every implementation runs in a child process of its own (clean compile times and peak memory), in f32, Taichi
synchronised, compile time reported apart. The implementations of one workload are timed in interleaved rounds
(each child runs one timed batch in turn, RUNS rounds after a warm-up): this machine's speed drifts by tens of
percent over seconds, and interleaving lets the drift fall on all of them alike. Rows give the median of the
rounds; the ratios are the median of the per-round ratios. Taichi's example
(examples/ggui_examples/mass_spring_3d_ggui.py inside the installed taichi) is imported with its ti.init pointed at
the same backend and its substep kernel run with the GUI left out; none of its code is in this repository.
"""

import json
import os
import select
import statistics
import subprocess
import sys
import tempfile

from ..args import UsageError
from ..files.paths import check_file
from ..files.staging import atomic_path
from . import plot

SIZES = (10, 32, 64, 128, 256)  # the net
SCALING = (32, 64, 128, 256, 512)  # the drape, for the scaling chart
NUMPY_MAX = 256  # NumPy's step is left out above (minutes a round)
BIYON = ("biyon-serial", "biyon-parallel")  # the drape's lanes both ways: where they cross is measured
RUNS = 7  # interleaved rounds (at least 5)


def add_parser(sub):
    p = sub.add_parser(
        "bench",
        help="throughput against NumPy and Taichi's cloth example",
        description="Substeps per second of the net and the drape (f32), side by side with a NumPy "
        "step and Taichi's own cloth example on the same machine, each in its own process, timed in "
        f"{RUNS} interleaved rounds (medians; the ratios are medians of per-round ratios).",
    )
    p.add_argument(
        "--sizes",
        help=f"sizes n (n×n knots), comma-separated (default: the net {','.join(map(str, SIZES))}, "
        f"the drape {','.join(map(str, SCALING))})",
    )
    p.add_argument("--scene", choices=("net", "drape"), help="only this scene")
    p.add_argument("--json", metavar="FILE", help="write the rows as JSON")
    p.add_argument(
        "--record",
        action="store_true",
        help="keep the measured serial/flow crossing for this machine's scenes (sim/step/machine.py); without it the "
        "bench changes nothing",
    )
    p.set_defaults(run=run)


def plan(args):
    sizes = SIZES
    if args.sizes is not None:
        try:
            sizes = tuple(int(s) for s in args.sizes.split(","))
        except ValueError:
            raise UsageError(
                f"--sizes: {args.sizes[:80]!r} is not a list of whole numbers; allowed: N,N,... each 2..1024"
            ) from None
        if not all(2 <= s <= 1024 for s in sizes):
            raise UsageError(f"--sizes: {args.sizes[:80]!r} is out of range; allowed: N,N,... each 2..1024")
    from sim.runtime import cuda_present

    arches = ["cpu"] + (["cuda"] if cuda_present() else [])
    jobs = []
    for arch in arches:
        if args.scene in (None, "net"):
            jobs += [(impl, "net", n, arch) for n in sizes for impl in ("biyon", "numpy")]
        if args.scene in (None, "drape"):
            drape = sizes if args.sizes else SCALING
            impls = (*BIYON, "taichi-example", "numpy")
            jobs += [(impl, "drape", n, arch) for n in drape for impl in impls]
    return [j for j in jobs if not (j[0] == "numpy" and (j[3] != "cpu" or j[2] > NUMPY_MAX))]


def run(args):
    jobs = plan(args)
    out = check_file(args.json, "--json", (".json",)) if args.json is not None else None  # before measuring
    groups = {}  # one workload (scene, n, arch), its implementations timed side by side
    for impl, scene, n, arch in jobs:
        groups.setdefault((scene, n, arch), []).append(impl)
    rows = []
    for (scene, n, arch), impls in groups.items():
        group = _measure_group(scene, n, arch, impls)
        for row in group:
            print(_line(row), file=sys.stderr, flush=True)
        rows += group
    print(_table(rows))
    crossing = plot.crossing(rows)
    if crossing and args.record:
        from sim.step import machine

        where = machine.record(crossing["lanes_serial_max_knots"], crossing)
        print(f"biyon bench: {crossing['says']}; scenes here now use it ({where})", file=sys.stderr)
    elif crossing:
        print(f"biyon bench: {crossing['says']}; --record keeps it for this machine's scenes", file=sys.stderr)
    elif args.record:
        print("biyon bench: no crossing measured (the drape at two sizes or more); nothing recorded", file=sys.stderr)
    if out:
        chart = out[: -len(".json")] + ".png"
        with atomic_path(out) as tmp, open(tmp, "w") as fh:
            json.dump(rows, fh, indent=1)
        if plot.plot(rows, chart):
            print(f"biyon bench: wrote {out} and {chart}", file=sys.stderr)
    return 0


class _Child:
    """One implementation's worker process: it compiles and calibrates, then times a batch per request."""

    def __init__(self, impl, scene, n, arch):
        self.row = dict(impl=impl, scene=scene, n=n, arch=arch)
        code = f"from app.bench.worker import worker; worker({impl!r}, {scene!r}, {n}, {arch!r}, {os.getpid()})"
        env = dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0")
        self.log = tempfile.TemporaryFile("w+")  # a file, not a pipe: a chatty child never blocks on it
        self.proc = subprocess.Popen(
            [sys.executable, "-c", code],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=self.log,
            text=True,
            env=env,
        )
        self.rates = []
        self.error = None

    def ready(self):
        self.row.update(self._ask(None))  # compile_s

    def end(self):
        """Stop it now if it is still running (an interrupt, a failure): no worker outlives the bench."""
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait()
        self.log.close()

    def _ask(self, command, timeout=900):
        """Send a command (None: just read), return the next JSON line; on failure, remember why."""
        if self.error:
            return {}
        try:
            if command:
                self.proc.stdin.write(command + "\n")
                self.proc.stdin.flush()
            while True:
                ready, _, _ = select.select([self.proc.stdout], [], [], timeout)
                line = self.proc.stdout.readline() if ready else ""
                if not line:
                    raise RuntimeError("no answer")
                if line.startswith("{"):
                    return json.loads(line)
        except (OSError, RuntimeError, ValueError):
            self.proc.kill()
            self.proc.wait()
            self.log.seek(0)
            tail = (self.log.read().strip().splitlines() or ["no output"])[-1]
            self.error = tail[:200]
            return {}

    def batch(self):
        rate = self._ask("run").get("rate")
        self.rates.append(rate)
        return rate

    def finish(self):
        self.row.update(self._ask("done"))
        self.proc.wait(timeout=60)
        row = dict(self.row)
        if self.error:
            row.update(substeps_per_s=None, knot_substeps_per_s=None, compile_s=None, peak_mem_mb=None)
            row["error"] = self.error
        else:
            rate = statistics.median(self.rates)
            row.update(substeps_per_s=rate, knot_substeps_per_s=rate * row["n"] ** 2)
        return row


def _measure_group(scene, n, arch, impls):
    children = []
    try:
        for impl in impls:  # started one by one: compiles do not overlap
            children.append(_Child(impl, scene, n, arch))
            children[-1].ready()
        for _ in range(RUNS):
            for child in children:
                child.batch()
        rows = [child.finish() for child in children]
    finally:  # also on Ctrl-C or SIGTERM: the workers end with the bench
        for child in children:
            child.end()
    mine = [c for c in children if c.row["impl"].startswith("biyon") and not c.error]
    ours = max(mine, key=lambda c: statistics.median(c.rates), default=None)  # the way a scene here runs it
    if ours:
        rows[children.index(ours)]["ratio_to"] = {
            c.row["impl"]: statistics.median([a / b for a, b in zip(ours.rates, c.rates, strict=True)])
            for c in children
            if not c.row["impl"].startswith("biyon") and not c.error
        }
    return rows


def _line(row):
    if row.get("error"):
        return f"{row['impl']:<15} {row['scene']:<6} {row['n']:>4}² {row['arch']:<5} failed: {row['error']}"
    return (
        f"{row['impl']:<15} {row['scene']:<6} {row['n']:>4}² {row['arch']:<5} "
        f"{row['substeps_per_s']:>12,.0f} substeps/s {row['knot_substeps_per_s']:>14,.0f} knot-substeps/s "
        f"compile {row['compile_s']:.2f} s, peak {row['peak_mem_mb']:.0f} MB"
        + (f"; {row['plan']}" if "plan" in row else "")
    )


def _table(rows):
    lines = ["impl            scene     n   arch      substeps/s   knot-substeps/s  compile_s  peak_MB  biyon is"]
    for r in rows:
        if r.get("error"):
            lines.append(f"{r['impl']:<15} {r['scene']:<6} {r['n']:>4}  {r['arch']:<5} failed: {r['error']}")
            continue
        ratios = ", ".join(f"{v:.1f}× {k}" for k, v in r.get("ratio_to", {}).items())
        lines.append(
            f"{r['impl']:<15} {r['scene']:<6} {r['n']:>4}  {r['arch']:<5} {r['substeps_per_s']:>12,.0f} "
            f"{r['knot_substeps_per_s']:>17,.0f} {r['compile_s']:>10.2f} {r['peak_mem_mb']:>8.0f}  {ratios}".rstrip()
        )
    return "\n".join(lines)
