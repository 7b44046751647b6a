"""The class report's cost at scale: a class of N task-8 files (the solution, the template, a wrong g, in turn)
checked without and then with --html; prints both wall times and the page's size.

    .venv/bin/python scripts/report_scale.py 100
"""

import os
import subprocess
import sys
import tempfile
import time

from report_shot import ROOT, task8_files


def main(n):
    solution, template = task8_files()
    kinds = [solution, template, solution.replace("9.8", "0.98")]
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(n):
            with open(os.path.join(tmp, f"s{i:03d}.py"), "w") as fh:
                fh.write(kinds[i % len(kinds)])
        times = {}
        for label, extra in (("plain", []), ("html", ["--html"])):
            start = time.perf_counter()
            subprocess.run(
                [sys.executable, "-m", "app", "check", "8", tmp, "--out", os.path.join(tmp, label), *extra],
                cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            )  # fmt: skip
            times[label] = time.perf_counter() - start
        size = os.path.getsize(os.path.join(tmp, "html", "report.html"))
    print(
        f"{n} task-8 files: check {times['plain']:.1f} s, with --html {times['html']:.1f} s "
        f"({100 * (times['html'] / times['plain'] - 1):+.1f} %), report {size / 1e6:.2f} MB"
    )


if __name__ == "__main__":
    from script_args import words

    main(int((words(__doc__, r"\d+", "N", most=1) or [100])[0]))
