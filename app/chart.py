"""`biyon chart work-precision | stability | energy`: the studies of studies/ drawn as PNG,
with the numbers as CSV.

Both run in f64 on the CPU (the charts say so) with a progress bar; --quick is the coarse version CI runs.
"""

import csv
import math
import os
import sys
import time

from sim.methods import REGISTRY

from .args import UsageError
from .files.paths import check_file, check_folder
from .files.staging import Staged

QUICK = {
    "work-precision": dict(ladder=(16, 32, 64, 128), repeats=2),
    "stability": dict(ks=(300,), cs=(2.5,), net=(6, 6)),  # a 6×6 net: its theory is 27× cheaper than 10×10's
    "energy": dict(seconds=10.0),
}
FULL = {
    "work-precision": dict(ladder=(1, 2, 4, 8, 16, 32, 64, 128), repeats=5),
    "stability": dict(ks=(100, 300, 1000, 3000), cs=(1.0, 2.5, 5.0, 10.0)),
    "energy": dict(seconds=60.0),
}
SCENES = ("spring", "chain", "net")
MARKERS = {m.name: m.marker for m in REGISTRY}  # and COLOURS: one look per method, from the registry
COLOURS = {m.name: m.colour for m in REGISTRY}


def add_parser(sub):
    p = sub.add_parser(
        "chart",
        help="work-precision, stability and energy charts (PNG + CSV)",
        description="Speed against accuracy, where each method fails, and how its energy drifts. f64 on the CPU.",
    )
    p.add_argument("kind", choices=("work-precision", "stability", "energy"))
    p.add_argument("--quick", action="store_true", help="a coarse version (CI): fewer steps, points and runs")
    p.add_argument(
        "--scene", action="append", choices=SCENES, help="only these scenes (repeatable; energy: chain and net)"
    )
    p.add_argument("--out", default="media", metavar="DIR", help="output folder (default media/)")
    p.set_defaults(run=run)


def machine():
    from sim.step.machine import cpu_model

    return f"{cpu_model()}, {os.cpu_count()} cores, taichi cpu, f64"


def run(args):
    from sim import runtime

    stem = {"work-precision": "work_precision"}.get(args.kind, args.kind)
    out = check_folder(args.out, "--out")
    for ext in (".png", ".csv"):
        if os.path.lexists(os.path.join(out, stem + ext)):
            check_file(os.path.join(out, stem + ext), "--out", (ext,))
    runtime.init("cpu", "f64")
    from studies import stability_chart, work_precision

    scenes = tuple(args.scene or SCENES)
    opts = (QUICK if args.quick else FULL)[args.kind]
    start = time.perf_counter()
    if args.kind == "work-precision":
        total = len(scenes) * len(MARKERS) * len(opts["ladder"])
        rows = _with_progress(total, lambda tick: work_precision.work_precision(scenes, progress=tick, **opts))
        stem = "work_precision"
        fig = _draw_work_precision(rows, scenes, work_precision, opts["repeats"])
    elif args.kind == "energy":
        from studies import energy_drift as energy

        if args.scene is None:
            scenes = energy.SCENES
        elif not set(scenes) <= set(energy.SCENES):
            bad = next(s for s in scenes if s not in energy.SCENES)
            raise UsageError(f"--scene: {bad!r} has no energy chart; allowed: {', '.join(energy.SCENES)}")
        total = len(scenes) * len(MARKERS) * 2
        rows = _with_progress(total, lambda tick: energy.drift_rows(scenes, progress=tick, **opts))
        fig = _draw_energy(rows, scenes, opts["seconds"])
    else:
        total = len(scenes) * len(MARKERS) * (len(opts["ks"]) + len(opts["cs"]))
        rows = _with_progress(total, lambda tick: stability_chart.stability_rows(scenes, progress=tick, **opts))
        stem = "stability"
        fig = _draw_stability(rows, scenes)
    with Staged(out) as stage:  # the PNG and its CSV together
        _write_csv(stage.path(f"{stem}.csv"), rows)
        fig.savefig(stage.path(f"{stem}.png"), dpi=110, format="png")
        stage.commit()
    print(
        f"biyon chart: {args.kind} in {time.perf_counter() - start:.0f} s -> {args.out}/{stem}.png, {stem}.csv",
        file=sys.stderr,
    )
    return 0


def _with_progress(total, work):
    if not sys.stderr.isatty():
        return work(None)
    from rich.progress import Progress

    with Progress(transient=True) as bar:
        job = bar.add_task("measuring", total=total)
        return work(lambda: bar.advance(job))


def _write_csv(path, rows):
    with open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


def _figure(ncols, nrows, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(nrows, ncols, figsize=(5.2 * ncols, 4.3 * nrows), squeeze=False)
    fig.suptitle(f"{title}\n{machine()}", fontsize=10)
    return fig, axes


def _draw_work_precision(rows, scenes, study, repeats):
    fig, axes = _figure(
        len(scenes),
        2,
        "Work against precision: error at t = 1 s, max over knots of |(Δx, Δv/ω)|, "
        f"ω = √(k/m); cost: min of {repeats} timed runs; orders fitted over the three "
        "smallest dt above the reference floor",
    )
    for col, name in enumerate(scenes):
        mine = [r for r in rows if r["scene"] == name]
        top = max((r["error"] for r in mine if r["status"] == "ok"), default=1.0)
        ref = mine[0]["reference_error"]
        for method, marker in MARKERS.items():
            pts = [r for r in mine if r["method"] == method]
            ok = [r for r in pts if r["status"] != "diverged"]
            order = study.fitted_order(rows, name, method)
            line = axes[0][col].loglog(
                [r["error"] for r in ok],
                [r["wall_s_per_sim_s"] for r in ok],
                marker=marker,
                color=COLOURS[method],
                label=method,
            )[0]
            axes[1][col].loglog(
                [r["dt"] for r in ok],
                [r["error"] for r in ok],
                marker=marker,
                color=line.get_color(),
                label=f"{method} (order {order:.2f})",
            )
            floor = [r for r in pts if r["status"] == "floor"]  # within 10× of the reference's own error
            axes[1][col].loglog(
                [r["dt"] for r in floor],
                [r["error"] for r in floor],
                "o",
                markersize=12,
                markerfacecolor="none",
                color="grey",
            )
            failed = [r for r in pts if r["status"] == "diverged"]
            for r in failed:  # diverged: drawn at the top edge, marked, not dropped
                axes[1][col].loglog([r["dt"]], [top * 10], marker="x", color=line.get_color(), markersize=9)
        knots = mine[0]["knots"]
        truth = "exact" if name == "spring" else f"RK4 ref. (own err {ref:.0e})"
        axes[0][col].set(title=f"{name}, {knots} knots, vs {truth}", xlabel="error", ylabel="wall s per simulated s")
        axes[1][col].set(xlabel="dt per step (s)", ylabel="error  (x: diverged, ring: reference floor)")
        axes[1][col].legend(fontsize=7)
        axes[0][col].legend(fontsize=7)
        for ax in (axes[0][col], axes[1][col]):
            ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    return fig


def _draw_stability(rows, scenes):
    fig, axes = _figure(
        len(scenes),
        2,
        "Largest stable dt: measured by bisection (markers) against linear theory "
        "(lines); stable = finite, no spring past 1.5× rest, energy not growing",
    )
    for col, name in enumerate(scenes):
        for row, swept in enumerate(("k", "c")):
            ax = axes[row][col]
            for method, marker in MARKERS.items():
                pts = sorted(
                    (r for r in rows if r["scene"] == name and r["method"] == method and r["swept"] == swept),
                    key=lambda r: r[swept],
                )
                if not pts:
                    continue
                xs = [r[swept] for r in pts]
                finite = [(x, r) for x, r in zip(xs, pts, strict=True) if math.isfinite(r["theory_dt"])]
                line = ax.loglog(
                    [x for x, _ in finite], [r["theory_dt"] for _, r in finite], "-", color=COLOURS[method], alpha=0.6
                )[0]
                measured = [(x, r["measured_dt"]) for x, r in zip(xs, pts, strict=True)]
                shown = [(x, m if math.isfinite(m) else 1.0) for x, m in measured]
                ax.loglog(
                    [x for x, _ in shown],
                    [m for _, m in shown],
                    marker,
                    color=line.get_color(),
                    label=method + (" (stable at every dt tried, ≤ 1 s)" if not finite else ""),
                )
            fixed = "c = 5" if swept == "k" else "k = 300"
            knots = next(r["knots"] for r in rows if r["scene"] == name)
            ax.set(title=f"{name} ({knots} knots), {fixed}", xlabel=swept, ylabel="largest stable dt (s)")
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def _draw_energy(rows, scenes, seconds):
    from studies.energy_drift import SAMPLE

    substeps = sorted({r["substeps"] for r in rows})
    fig, axes = _figure(
        len(substeps),
        len(scenes),
        f"Energy drift without dampers: |E(t) − E(0)| / (E(0) − E(rest)), the largest in each {SAMPLE:g} s, over "
        f"{seconds:g} s\nthe symplectic semi-implicit Euler and verlet stay in a band, the others drift; "
        "a curve that stops diverged",
    )
    for row, name in enumerate(scenes):
        for col, n in enumerate(substeps):
            ax = axes[row][col]
            for method, marker in MARKERS.items():
                pts = [r for r in rows if r["scene"] == name and r["substeps"] == n and r["method"] == method]
                ok = [r for r in pts if r["status"] == "ok"]
                gone = pts and pts[-1]["status"] == "diverged"
                label = method + (f" (diverged at {pts[-1]['t']:.3g} s)" if gone else "")
                size = [max(abs(r["rel_error"]), 1e-12) for r in ok]
                ax.plot([r["t"] for r in ok], size, color=COLOURS[method], label=label, linewidth=1)
                if ok:
                    ax.plot([ok[-1]["t"]], [size[-1]], marker=marker, color=COLOURS[method])
            ax.set_yscale("log")
            knots = "6-knot chain (task 6, c = 0)" if name == "chain" else "10×10 net (task 8, c = 0)"
            ax.set(
                title=f"{knots}, {n} substep(s): h = 1/{60 * n} s",
                xlabel="t (s)",
                ylabel="|relative energy error|",
            )
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=6)
    fig.tight_layout()
    return fig
