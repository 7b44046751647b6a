"""SIGTERM at a random moment inside one module's import (docs/files.md): `biyon render --task 4 --solution`,
a sitecustomize.py that starts a timer thread when the import of MODULE starts (uniform in 0..WITHIN s), which
sends the process SIGTERM, N runs; the exit codes counted, a run alive after 30 s counted as a hang (and
killed with its children).

    .venv/bin/python scripts/signal_at_import.py [--at taichi._lib.core.taichi_python] [--within 0.04] [--runs 40]

`--at taichi._lib.core.taichi_python --within 0.04` lands in taichi_python's native init (pybind11); `--at
taichi._lib --within 0.004` lands in importlib's own code and in the garbage collector's finalizers.
"""

import argparse
import collections
import os
import signal
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOLUTION = os.path.join(ROOT, "exercises", "solutions", "task4.py")

# the kill comes from a thread, as from outside: the handler then runs in the code the main thread is in
ARM = """
import os, random, signal, sys, threading


class Arm:
    def find_spec(self, name, path=None, target=None):
        if name == {at!r}:
            sys.meta_path.remove(self)
            kill = threading.Timer(random.uniform(0.0, {within!r}), os.kill, (os.getpid(), signal.SIGTERM))
            kill.daemon = True
            kill.start()


sys.meta_path.insert(0, Arm())
"""


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--at", default="taichi._lib.core.taichi_python", help="the module whose import arms the timer")
    p.add_argument("--within", type=float, default=0.04, help="the timer's longest delay, s")
    p.add_argument("--runs", type=int, default=40)
    args = p.parse_args()
    codes, odd = collections.Counter(), []
    with tempfile.TemporaryDirectory() as site:
        with open(os.path.join(site, "sitecustomize.py"), "w") as fh:
            fh.write(ARM.format(at=args.at, within=args.within))
        env = dict(os.environ, PYTHONPATH=os.pathsep.join([site, ROOT]), ENABLE_TAICHI_HEADER_PRINT="0")
        env.pop("DISPLAY", None)
        for _ in range(args.runs):
            out = os.path.join(site, "out")
            argv = [sys.executable, "-m", "app", "render", "--task", "4", "--solution", SOLUTION, "--frames", "120"]
            proc = subprocess.Popen([*argv, "--out", out], cwd=site, env=env, stdout=subprocess.DEVNULL,
                                    stderr=subprocess.PIPE, text=True, start_new_session=True)  # fmt: skip
            try:
                _, err = proc.communicate(timeout=30)
                code = proc.returncode
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)  # the command and every child of it
                _, err = proc.communicate()
                code = "hang"
            codes[code] += 1
            if code != 143 or "Traceback" in err:
                odd.append((code, [ln for ln in err.splitlines() if ln and not ln.startswith(" ")][:4]))
    print(f"{args.runs} runs, SIGTERM within {args.within} s of the import of {args.at}: "
          + ", ".join(f"{k}: {v}" for k, v in sorted(codes.items(), key=str)))  # fmt: skip
    for code, lines in odd[:5]:  # stderr's lines that are not a traceback's frames
        print(f"  {code}: " + (" | ".join(lines) if lines else "(nothing on stderr)"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
