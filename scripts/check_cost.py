"""What a check costs (docs/testing.md): `check()` in this process on a few files of the mutation corpus
(tests/mutants.py), sandboxed as `biyon check` runs them, 3 runs each: the best wall time, and the median CPU
time of the whole machine over the run (the sandbox's processes are not this process's children to the kernel's
accounting, so only /proc/stat sees them: run it on an otherwise idle machine).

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


def machine_cpu():
    """CPU seconds that the whole machine has spent busy (user, nice, system, irq, softirq), or None."""
    try:
        with open("/proc/stat") as fh:
            ticks = [int(t) for t in fh.readline().split()[1:]]
    except OSError:
        return None
    return (ticks[0] + ticks[1] + ticks[2] + ticks[5] + ticks[6]) / os.sysconf("SC_CLK_TCK")


def main(ids):
    corpus = {m.id: m for m in mutants.corpus()}
    with tempfile.TemporaryDirectory() as folder:
        for name in ids:
            m = corpus[name]
            path = os.path.join(folder, "submission.py")
            with open(path, "w") as fh:
                fh.write(m.text)
            took, cpu = [], []
            for _ in range(3):
                start, busy = time.perf_counter(), machine_cpu()
                result = check(m.task, path)
                took.append(time.perf_counter() - start)
                if busy is not None:
                    cpu.append(machine_cpu() - busy)
            line = f"{name:<28} {result['status']:<5} {min(took):.2f} s (best of 3)"
            if cpu:
                line += f", {sorted(cpu)[1]:.2f} s of CPU (median)"
            print(line, flush=True)


if __name__ == "__main__":
    from script_args import either, words

    main(words(__doc__, either(m.id for m in mutants.corpus()), "ID (tests/mutants.py)") or DEFAULT)
