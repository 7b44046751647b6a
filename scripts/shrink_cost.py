"""What a failing check costs now that it shrinks its counterexample (docs/checker.md): one file of each class of
tests/test_shrink.py per task, checked as `biyon check` checks it (sandboxed), N runs each: the median and the
largest wall time per task.

    .venv/bin/python scripts/shrink_cost.py [--runs 3]

Run it on an otherwise idle machine: the figures are wall times.
"""

import argparse
import os
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [ROOT, os.path.join(ROOT, "tests")]
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")

import test_shrink as classes  # noqa: E402

from exercises.checker import check  # noqa: E402

FILES = {  # task: (class, make)
    2: ("mirrored", classes.mirrored),
    3: ("length at import", classes.length_at_import),
    4: ("stretched only", classes.stretched_only),
    5: ("kept velocity", classes.kept_velocity),
    6: ("speeds damper", classes.speeds_damper),
    7: ("one stage off", classes.one_stage_off),
    8: ("stretched only", classes.stretched_only),
}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=3)
    args = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        for task, (name, make) in FILES.items():
            path = os.path.join(folder, f"task{task}.py")
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(make(task))
            times, status = [], ""
            for _ in range(args.runs):
                start = time.perf_counter()
                result = check(task, path)
                times.append(time.perf_counter() - start)
                status = result["status"]
            times.sort()
            shrunk = "counterexample" in result
            print(f"task {task} ({name}): {status}, shrunk {shrunk}, median {times[len(times) // 2]:.2f} s, "
                  f"max {times[-1]:.2f} s over {args.runs} runs", flush=True)  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
