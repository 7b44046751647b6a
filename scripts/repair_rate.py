"""How often the class report's smallest repair (exercises/checker/repair.py) is found on the generated mutants,
and how often it is the mutant's own inverse (the repaired text is the reference solution's, to the AST), per
task (docs/checker.md).

    .venv/bin/python scripts/repair_rate.py [N] [TASK ...]   (N mutants drawn a task, 12 by default)

The draw is tests/generate.py's (random.Random(0).sample of each task's mutants); every mutant is checked as a
class check with --html checks it (sandboxed, repair=True), two at a time.
"""

import ast
import os
import random
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [ROOT, os.path.join(ROOT, "tests")]
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")

import generate  # noqa: E402

from exercises.checker import check  # noqa: E402
from exercises.checker.repair import candidates  # noqa: E402


def _same(a, b):
    return ast.dump(ast.parse(a)) == ast.dump(ast.parse(b))


def main(argv):
    count = int(argv[0]) if argv else 12
    tasks = [int(t) for t in argv[1:]] or [t for t in generate.TASKS if t != 2]
    folder = tempfile.mkdtemp()

    def one(item):
        task, n, source = item
        path = os.path.join(folder, f"t{task}_{n}.py")
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(source)
        result = check(task, path, repair=True)
        found = result.get("repair") or {}
        inverse = False
        if "line" in found:
            text = next(t for line, was, now, t in candidates(source)
                        if (line, was, now) == (found["line"], found["was"], found["now"]))  # fmt: skip
            inverse = _same(text, generate.solution(task))
        return task, result["status"], "counterexample" in result, "line" in found, inverse, found.get("seconds", 0)

    items = []
    for task in tasks:
        drawn = random.Random(0).sample(generate.mutants(task), count)
        items += [(task, n, source) for n, (_, source) in enumerate(drawn)]
    start = time.perf_counter()
    with ThreadPoolExecutor(2) as pool:
        rows = list(pool.map(one, items))
    print(f"{len(rows)} mutants in {time.perf_counter() - start:.0f} s")
    for task in tasks:
        mine = [r for r in rows if r[0] == task]
        failing = [r for r in mine if r[1] == "fail"]
        shrunk = [r for r in failing if r[2]]
        repaired = [r for r in shrunk if r[3]]
        inverse = [r for r in repaired if r[4]]
        search = sorted(r[5] for r in shrunk) or [0]
        print(f"task {task}: drawn {len(mine)}, failing {len(failing)}, with a counterexample {len(shrunk)}, "
              f"repaired {len(repaired)}, the inverse {len(inverse)}; search median {search[len(search) // 2]:.1f} s, "
              f"max {search[-1]:.1f} s", flush=True)  # fmt: skip
    return 0


if __name__ == "__main__":
    from script_args import words

    sys.exit(main(words(__doc__, r"\d+", "N TASK ...")))
