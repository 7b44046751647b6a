"""The live window with a student's file (demo --solution): fps on tasks 1-8, the exchange's cost per frame, and
the latency from a save to the new file running on task 8, cold (the first save) and warm (the next ones).

    .venv/bin/python scripts/live_speed.py [--baseline CHECKOUT ...] [--repeats 3] [--frames 1500] [--saves 4]
                                           [--tasks 1,4,8]

Each task's demo runs in its own process under a private Xvfb, with --frames and --stats; the fps is the median
frame's after the background checker ended. --baseline runs another checkout's app (the one before a change)
with this interpreter, taking turns with this one. docs/live.md has the figures."""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def start_xvfb():
    """A private Xvfb on a display number it picks (tests/conftest.py has the same; importing it would set the
    suite's fast-compile switch for the demos too)."""
    read, write = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1280x800x24"], pass_fds=(write,),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    os.close(write)
    text = b""
    while not text.endswith(b"\n"):
        chunk = os.read(read, 16)
        if not chunk:
            break
        text += chunk
    os.close(read)
    return proc, f":{text.strip().decode()}"


def demo(root, display, task, solution, frames, stats, extra=()):
    env = dict(os.environ, DISPLAY=display, ENABLE_TAICHI_HEADER_PRINT="0", PYTHONPATH=root)
    argv = [sys.executable, "-m", "app", "demo", "--task", str(task), "--solution", solution, "--stats", stats]
    return subprocess.Popen(
        argv + ["--frames", str(frames), *extra], cwd=root, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE
    )


def fps_once(root, display, task, frames, work):
    stats = os.path.join(work, f"fps{task}.json")
    proc = demo(root, display, task, os.path.join(HERE, "exercises", "solutions", f"task{task}.py"), frames, stats)
    _, err = proc.communicate(timeout=600)
    if proc.returncode:
        raise SystemExit(f"task {task}: demo exit {proc.returncode}: {err.decode()[-500:]}")
    with open(stats) as fh:
        data = json.load(fh)
    live = data.get("live", {})
    # the frames after the background checker ended (the whole run where there is none: a baseline)
    out = {"fps": live.get("fps_idle") or data["fps_by_task"][str(task)]}
    for key in ("fps_checking", "exchange_ms", "update_ms"):
        if live.get(key) is not None:
            out[key] = live[key]
    for phase, ms in data.get("frame_ms_by_task", {}).get(str(task), {}).items():  # where a frame's time goes
        out[f"{phase}_ms"] = ms
    return out


def fps(roots, display, frames, repeats, work, tasks=range(1, 9)):
    """Each task's median over `repeats` runs, the roots taking turns (the machine's drift hits both alike)."""
    out = {}
    for task in tasks:
        runs = {root: [] for root in roots}
        for _ in range(repeats):
            for root in roots:
                runs[root].append(fps_once(root, display, task, frames, work))
        out[task] = {}
        for root, got in runs.items():
            out[task][root] = {k: round(sorted(r[k] for r in got)[len(got) // 2], 3) for k in got[0]}
        print(f"task {task}: {out[task]}", flush=True)
    return out


def saves(root, display, count, work):
    """Task 8 with a copy of the solution; each save changes g, and the stats record each reload's latency."""
    mine = os.path.join(work, "mine8.py")
    source = open(os.path.join(HERE, "exercises", "solutions", "task8.py")).read()
    with open(mine, "w") as fh:
        fh.write(source)
    stats = os.path.join(work, "saves.json")
    proc = demo(root, display, 8, mine, 0, stats)
    time.sleep(8)  # opened, compiled, running
    for n in range(count):
        with open(mine, "w") as fh:
            fh.write(source.replace("g = (0.0, -9.8, 0.0)", f"g = (0.0, -{9.8 + n + 1:.1f}, 0.0)"))
        time.sleep(4)
    subprocess.run(["xdotool", "search", "--name", "Biyooooooooon", "key", "q"], env=dict(os.environ, DISPLAY=display))
    proc.communicate(timeout=60)
    with open(stats) as fh:
        data = json.load(fh)
    reloads = [r for r in data["live"]["reloads"] if r["reason"] == "save"]
    print("saves:", json.dumps(reloads), flush=True)
    return reloads


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", default=HERE)
    ap.add_argument("--baseline", metavar="CHECKOUT", action="append", default=[],
                    help="another checkout's fps beside, run for run (again for more)")  # fmt: skip
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--frames", type=int, default=1500)
    ap.add_argument("--saves", type=int, default=4, help="0: fps only")
    ap.add_argument("--tasks", default="1,2,3,4,5,6,7,8", help="the tasks whose fps is measured, e.g. 1,4,8")
    args = ap.parse_args()
    xvfb, display = start_xvfb()
    work = tempfile.mkdtemp(prefix="biyon-live-speed-")
    try:
        roots = [os.path.abspath(args.root)] + [os.path.abspath(b) for b in args.baseline]
        tasks = [int(t) for t in args.tasks.split(",")]
        result = {"fps": fps(roots, display, args.frames, args.repeats, work, tasks)}
        if args.saves:
            result["saves"] = saves(os.path.abspath(args.root), display, args.saves, work)
        print(json.dumps(result))
    finally:
        xvfb.terminate()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
