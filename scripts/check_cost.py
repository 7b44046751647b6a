"""What a check costs (docs/testing.md): `check()` in this process on a few files of the mutation corpus
(tests/mutants.py), each the best of 3 runs, sandboxed as `biyon check` runs them.

    .venv/bin/python scripts/check_cost.py ["ID" ...]   (default: task4 dt ×0.5, task6 literal c, task8 v update sign)
"""

import os
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [ROOT, os.path.join(ROOT, "tests")]
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")

import mutants  # noqa: E402

from exercises.checker import check  # noqa: E402

DEFAULT = ("task4 dt ×0.5", "task6 literal c", "task8 v update sign")


def main(ids):
    corpus = {m.id: m for m in mutants.corpus()}
    with tempfile.TemporaryDirectory() as folder:
        for name in ids:
            m = corpus[name]
            path = os.path.join(folder, "submission.py")
            with open(path, "w") as fh:
                fh.write(m.text)
            took = []
            for _ in range(3):
                start = time.perf_counter()
                result = check(m.task, path)
                took.append(time.perf_counter() - start)
            print(f"{name:<28} {result['status']:<5} {min(took):.2f} s (best of 3)", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:] or DEFAULT)
