"""The checker's child process: runs a student's update() from states the parent chose, and writes the
trajectories back. It decides nothing: every verdict is computed by the parent from these numbers.

Run as `python -I runner.py job.json` in a temporary folder; it imports only taichi and numpy (biyon's own
packages are blocked, so a submission cannot borrow the answer key).
"""

import importlib.abc
import importlib.util
import json
import os
import sys
import traceback

BLOCKED = ("sim", "app", "exercises")


class _Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in BLOCKED:
            raise ImportError(f"the checker does not let a submission import {name!r}")
        return None


def _tail(exc):
    """The last frame inside the submission and the error line, short."""
    tb = traceback.extract_tb(exc.__traceback__)
    mine = [f for f in tb if f.filename.endswith("submission.py")]
    where = f" (line {mine[-1].lineno}: {mine[-1].line})" if mine else ""
    text = f"{type(exc).__name__}: {exc}".strip()
    return (text.splitlines()[-1] if text else type(exc).__name__)[:300] + where


def write_json(path, data):
    with open(path + ".tmp", "w") as fh:
        json.dump(data, fh)
    os.replace(path + ".tmp", path)


def main(job_path):
    with open(job_path) as fh:
        job = json.load(fh)
    import numpy as np
    import taichi as ti

    # one thread: a racy update is then at least deterministic, and reads as the serial code it is
    ti.init(arch=ti.cpu, default_fp=ti.f64, cpu_max_num_threads=1, log_level=ti.ERROR)
    sys.meta_path.insert(0, _Block())
    try:
        spec = importlib.util.spec_from_file_location("submission", job["module"])
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    except BaseException as exc:  # SyntaxError, ImportError, SystemExit, anything
        write_json("module.json", {"error": _tail(exc), "kind": type(exc).__name__})
        return
    position = getattr(module, "position", None)
    try:
        position = np.asarray(position, dtype=float).tolist() if position is not None else None
    except (TypeError, ValueError):
        position = "unreadable"
    update = getattr(module, "update", None)
    write_json("module.json", {"position": position, "has_update": callable(update)})
    if not callable(update):
        return
    data = np.load("probes.npz")
    fields = {}
    for n, probe in enumerate(job["probes"]):
        x0, v0, fixed = data[f"x{n}"], data[f"v{n}"], data[f"fixed{n}"]
        key = x0.shape
        if key not in fields:  # same shape, same fields: the submission's kernels compile once
            fields[key] = (
                ti.Vector.field(x0.shape[1], ti.f64, x0.shape[0]),
                ti.Vector.field(x0.shape[1], ti.f64, x0.shape[0]),
                ti.field(ti.i32, x0.shape[0]),
            )
        x, v, pin = fields[key]
        x.from_numpy(x0)
        v.from_numpy(v0)
        pin.from_numpy(fixed.astype(np.int32))
        xs, vs = [x0], [v0]
        status = {"ok": True}
        try:
            for _ in range(probe["frames"]):
                update(x, v, pin)
                xs.append(x.to_numpy())
                vs.append(v.to_numpy())
        except BaseException as exc:
            status = {"ok": False, "error": _tail(exc), "frame": len(xs) - 1}
        np.savez(f"result{n}.npz", x=np.stack(xs), v=np.stack(vs))
        write_json(f"status{n}.json", status)


if __name__ == "__main__":
    main(sys.argv[1])
