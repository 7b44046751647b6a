"""Where a quick chart's study spends its time (docs/testing.md): the study as `biyon chart KIND --quick` runs it,
in this process under cProfile, f64 on one CPU thread with the suite's compile settings (BIYON_FAST_COMPILE=1,
as the suite's chart tests run it); the functions that took the most time of their own, and the calls of those
named on the command line.

    .venv/bin/python scripts/study_profile.py work-precision|stability|energy [--top N] [NAME ...]
"""

import argparse
import cProfile
import os
import pstats
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")
os.environ.setdefault("BIYON_FAST_COMPILE", "1")
os.environ.setdefault("TI_CPU_MAX_NUM_THREADS", "1")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("kind", choices=("work-precision", "stability", "energy"))
    p.add_argument("--top", type=int, default=25)
    p.add_argument("names", nargs="*", help="functions whose call counts and times to show (a pstats pattern)")
    args = p.parse_intermixed_args()

    from app.chart import QUICK, SCENES
    from sim import runtime

    runtime.init("cpu", "f64")
    from studies import energy_drift, stability_chart, work_precision

    opts = QUICK[args.kind]
    study = {
        "work-precision": lambda: work_precision.work_precision(SCENES, **opts),
        "stability": lambda: stability_chart.stability_rows(SCENES, **opts),
        "energy": lambda: energy_drift.drift_rows(energy_drift.SCENES, **opts),
    }[args.kind]
    profile = cProfile.Profile()
    start = time.perf_counter()
    profile.runcall(study)
    print(f"{args.kind} --quick: {time.perf_counter() - start:.1f} s under the profiler")
    stats = pstats.Stats(profile)
    stats.sort_stats("tottime").print_stats(args.top)
    for name in args.names:
        stats.print_stats(name)


if __name__ == "__main__":
    main()
