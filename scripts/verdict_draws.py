"""Does a verdict depend on the draw? A check draws its random states from a seed (the file's content and the
checker's version by default, so a re-run agrees with itself), and the items must not depend on which seed.
This checks each file of the mutation corpus (tests/mutants.py, with its correct alternatives), of the classes
of mistakes (tests/test_classes.py) and of the generated mutants (tests/generate.py) several times, sandboxed as
`biyon check` runs them, and prints every file whose failing items differ between its draws (docs/checker.md).

    .venv/bin/python scripts/verdict_draws.py [--corpus hand|classes|generated|all] [--draws 2] [--jobs 2]
"""

import argparse
import os
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [ROOT, os.path.join(ROOT, "tests")]
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")


def files(corpus):
    """[(name, task, source)] of the chosen corpus."""
    out = []
    if corpus in ("hand", "all"):
        import mutants

        out += [(m.id, m.task, m.text) for m in mutants.corpus()]
        out += [(name, task, text) for name, task, text in mutants.alternatives()]
    if corpus in ("classes", "all"):
        import test_classes

        out += [(name, task, make(task)) for name, task, make, _, _ in test_classes.CASES]
    if corpus in ("generated", "all"):
        import generate

        out += [(name, task, text) for task in generate.TASKS for name, text in generate.mutants(task)]
    return out


def draws(job):
    """The (verdict, failing items) of each of `count` checks of one file."""
    (name, task, text), count = job
    from exercises.checker import check

    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "submission.py")
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(text)
        out = []
        for draw in range(count):  # seeds 0, 1, …: the default seed would draw the same states every time
            result = check(task, path, seed=draw)
            out.append((result["status"], tuple(sorted(t["id"] for t in result["tests"] if t["status"] != "pass"))))
    return name, out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--corpus", choices=("hand", "classes", "generated", "all"), default="all")
    p.add_argument("--draws", type=int, default=2, help="checks of each file (at least 2)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="files checked at once")
    args = p.parse_args()
    if args.draws < 2:
        p.error(f"--draws: {args.draws} is too few; allowed: 2 or more")
    todo = files(args.corpus)
    items = verdicts = 0
    with ProcessPoolExecutor(args.jobs) as pool:
        for name, out in pool.map(draws, [(f, args.draws) for f in todo]):
            if len(set(out)) > 1:
                items += 1
                verdicts += len({status for status, _ in out}) > 1
                print(f"{name}: " + " | ".join(f"{s} {', '.join(ids) or '-'}" for s, ids in out), flush=True)
    print(f"{len(todo)} files, {args.draws} draws each: {items} with failing items that differ, {verdicts} of them "
          f"with a verdict that differs")  # fmt: skip
    return 1 if items else 0


if __name__ == "__main__":
    sys.exit(main())
