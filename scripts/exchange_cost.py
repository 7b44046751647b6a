"""Where the live window's exchange goes (docs/live.md): a task's reference solution in its sandboxed child, the
scene asked for one frame at a time with 8 ms between (a window drawing), then each piece timed on its own.

    .venv/bin/python scripts/exchange_cost.py [TASK]   (default 8; f32, the CPU)
"""

import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")

import numpy as np  # noqa: E402

from app.live.student import Student  # noqa: E402
from sim import build  # noqa: E402


def each_us(work, count):
    start = time.perf_counter()
    for _ in range(count):
        work()
    return (time.perf_counter() - start) / count * 1e6


def main(task):
    path = os.path.join(ROOT, "exercises", "solutions", f"task{task}.py")
    student = Student.open(path, task, "cpu", "f32", verdicts=False)
    try:
        sc = student.scene(student.configure(build(task, settings=dict(precision="f32", arch="cpu"))))
        end = time.perf_counter() + 60
        while sc.frame < 30 and time.perf_counter() < end:  # loaded, compiled, running
            sc.advance(1)
            student.poll()
            time.sleep(0.005)
        times = student.link.times["exchange"]
        times.clear()
        for _ in range(1000):
            sc.advance(1)
            time.sleep(0.008)
        print(f"task {task}: the exchange, median of 1000 frames: {np.median(times) * 1e3:.2f} ms")
        x, v, _ = sc.state_out()
        put = each_us(lambda: sc._put(x, v, sc._no_pins, 0), 2000)
        print(f"  the state into the fields (one launch): {put:.0f} µs")
        print(f"  the state out of them (after the mouse): {each_us(sc.state_out, 2000):.0f} µs")
        link = student.link

        def round_trip():
            link.send_next()
            while link.answer(False) is None:
                pass

        print(f"  the child's round trip, its update() included: {each_us(round_trip, 500):.0f} µs")
    finally:
        student.close()


if __name__ == "__main__":
    from script_args import words

    main((words(__doc__, "[1-8]", "TASK", most=1) or ["8"])[0])
