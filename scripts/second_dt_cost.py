"""What the second dt costs a failing check (docs/checker.md): each file of tests/test_shrink.py's "scaled by dt"
class and its control, checked as `biyon check` checks it, with the second dt and without it (scaling.second_dt
replaced by one that asks nothing), in turns, N runs each: the median wall time of both and their difference.

    .venv/bin/python scripts/second_dt_cost.py [--runs 3]

Run it on an otherwise idle machine: the figures are wall times.
"""

import argparse
import os
import statistics
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [ROOT, os.path.join(ROOT, "tests")]
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")

import test_shrink as classes  # noqa: E402

from exercises.checker import check, scaling  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=3)
    args = p.parse_args(argv)
    asking = scaling.second_dt
    files = [(f"{t} {term} {how}", t, classes.scaled_by_dt(t, term, how)) for t, term, how in classes.SCALED]
    control = classes.changed(classes.solution(5), "acc[i] = f / m + ti.Vector(g)", "acc[i] = f / m + 2 * ti.Vector(g)")
    files.append(("5 gravity twice (control)", 5, control))
    print(f"{'file':28} {'with (s)':>9} {'without (s)':>12} {'difference':>11}")
    with tempfile.TemporaryDirectory() as tmp:
        for name, task, text in files:
            path = os.path.join(tmp, f"t{task}.py")
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(text)
            times = {True: [], False: []}
            for _ in range(args.runs):
                for on in (True, False):
                    scaling.second_dt = asking if on else (lambda *a: None)
                    start = time.perf_counter()
                    check(task, path)
                    times[on].append(time.perf_counter() - start)
            scaling.second_dt = asking
            w, wo = statistics.median(times[True]), statistics.median(times[False])
            print(f"{name:28} {w:9.2f} {wo:12.2f} {w - wo:+11.2f}")


if __name__ == "__main__":
    main()
