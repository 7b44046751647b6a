"""The checker's child process: runs a student's update() from states the parent chose, and writes the
trajectories back. It decides nothing: every verdict is computed by the parent from these numbers.

Run as `python -I runner.py job.json` in a temporary folder (inside the sandbox); it imports only taichi and
numpy, and biyon's own packages are blocked, so a submission cannot borrow the answer key.

A job has variants: the file as written, and the file with some module constants replaced (k = 411.0 instead
of k = 300.0 ...). A variant is the file's source with those top-level assignments rewritten, imported as a
module of its own, so that Taichi compiles its kernels afresh with the new values, and everything the file
derives from them (a spring table built from h, a field sized from position) follows.
"""

import ast
import importlib.abc
import json
import os
import sys
import traceback
import types

BLOCKED = ("sim", "studies", "app", "exercises", "biyon")
CONSTANTS = ("dt", "l0", "k", "m", "g", "c", "h", "NI", "NJ")  # reported as written, when the file defines them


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


def rewrite(source, overrides):
    """The source with each top-level `name = ...` in overrides given the new value; and the names replaced."""
    tree = ast.parse(source, "submission.py")
    done = set()
    for node in tree.body:
        target = node.targets[0] if isinstance(node, ast.Assign) and len(node.targets) == 1 else None
        if isinstance(node, ast.AnnAssign) and node.value is not None:
            target = node.target
        if isinstance(target, ast.Name) and target.id in overrides:
            node.value = ast.copy_location(ast.parse(repr(overrides[target.id]), mode="eval").body, node.value)
            ast.fix_missing_locations(node)
            done.add(target.id)
        elif isinstance(target, ast.Tuple) and isinstance(node.value, ast.Tuple):  # NI, NJ = 10, 10
            pairs = list(zip(target.elts, node.value.elts, strict=False))
            for q, (name, _) in enumerate(pairs):
                if isinstance(name, ast.Name) and name.id in overrides and len(target.elts) == len(node.value.elts):
                    value = ast.parse(repr(overrides[name.id]), mode="eval").body
                    node.value.elts[q] = ast.copy_location(value, node.value.elts[q])
                    done.add(name.id)
            ast.fix_missing_locations(node)
    return tree, sorted(done)


def load(source, name, overrides, filename="submission.py"):
    """The file as a module named `name`. Another text than the file on disk (a candidate repair) gets a
    filename of its own in linecache, where Taichi reads a kernel's source from."""
    if filename != "submission.py":
        import linecache

        linecache.cache[filename] = (len(source), None, source.splitlines(True), filename)
    tree, done = rewrite(source, overrides) if overrides else (ast.parse(source, filename), [])
    module = types.ModuleType(name)
    module.__file__ = filename
    sys.modules[name] = module  # Taichi's kernels look their module up for globals
    exec(compile(tree, filename, "exec"), module.__dict__)
    return module, done


def _number(value):
    """A constant as plain JSON numbers, or None."""
    try:
        import numpy as np

        arr = np.asarray(value, dtype=float)
        return arr.tolist() if arr.ndim <= 1 and np.isfinite(arr).all() else None
    except (TypeError, ValueError):
        return None


def _front_end():
    """sim/frontend.py, from the copy beside this file, or None where there is none."""
    import importlib.util

    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "frontend.py")
    if not os.path.exists(path):
        return None
    spec = importlib.util.spec_from_file_location("_biyon_frontend", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def start_taichi():
    """Taichi as a submission's child runs it (the checker's and the live window's); then biyon's packages are
    blocked. One thread: a racy update is then at least deterministic, and reads as the serial code it is. Each
    load compiles its kernels afresh and runs them a few frames on a few hundred knots: compiling is the cost, so
    Taichi's optimiser is off, loops are not wrapped for a thread pool, and there is no offline cache to read or
    write (the folder goes with the child). Taichi is imported without its slow class test and its front end's
    text work is memoised (sim/frontend.py: the variants share their source positions)."""
    front = _front_end()
    if front is not None:
        front.quick_taichi_import()
    import taichi as ti

    ti.init(
        arch=ti.cpu,
        default_fp=ti.f64,
        cpu_max_num_threads=1,
        log_level=ti.ERROR,
        advanced_optimization=False,
        offline_cache=False,
        make_cpu_multithreading_loop=False,  # one thread: plain loops, no pool to hand each launch to
    )
    if front is not None:
        front.memoise_front_end()
    sys.meta_path.insert(0, _Block())
    return ti


def state_kernel(ti):
    """copy(x, v, pin, xa, va, pa, into): a state into the fields (into = 1, pins too) or out of them (0), in one
    launch, and one kernel compiled per field set (Taichi's from_numpy and to_numpy compile a kernel per field,
    and each compile is a large share of a failing check)."""

    @ti.kernel
    def copy(x: ti.template(), v: ti.template(), pin: ti.template(), xa: ti.types.ndarray(), va: ti.types.ndarray(),
             pa: ti.types.ndarray(), into: ti.i32):  # fmt: skip
        for i in range(xa.shape[0]):
            for d in ti.static(range(x.n)):
                if into:
                    x[i][d] = xa[i, d]
                    v[i][d] = va[i, d]
                else:
                    xa[i, d] = x[i][d]
                    va[i, d] = v[i][d]
            if into:
                pin[i] = pa[i]

    return copy


def run_probes(update, probes, data, prefix, fields, copy, ti):
    """Run update() from each probe's state for its frames; write result{prefix}{n}.npz and status{prefix}{n}.json."""
    import numpy as np

    for n, probe in enumerate(probes):
        tag = f"{prefix}{n}"
        x0, v0, fixed = data[f"x{tag}"], data[f"v{tag}"], data[f"fixed{tag}"]
        key = x0.shape
        if key not in fields:  # same shape, same fields: a variant's kernels compile once
            fields[key] = (
                ti.Vector.field(x0.shape[1], ti.f64, x0.shape[0]),
                ti.Vector.field(x0.shape[1], ti.f64, x0.shape[0]),
                ti.field(ti.i32, x0.shape[0]),
            )
        x, v, pin = fields[key]
        pins = fixed.astype(np.int32)
        copy(x, v, pin, x0, v0, pins, 1)
        xs, vs = np.empty((probe["frames"] + 1, *x0.shape)), np.empty((probe["frames"] + 1, *x0.shape))
        xs[0], vs[0] = x0, v0
        status, done = {"ok": True}, 0
        try:
            for f in range(1, probe["frames"] + 1):
                update(x, v, pin)
                copy(x, v, pin, xs[f], vs[f], pins, 0)
                done = f
        except BaseException as exc:
            status = {"ok": False, "error": _tail(exc), "frame": done}
        np.savez(f"result{tag}.npz", x=xs[: done + 1], v=vs[: done + 1])
        write_json(f"status{tag}.json", status)


def serve(source, loaded, fields, copy, ti):
    """After the job: the parent asks for more probes (a shrunk counterexample), one round a line on stdin
    ({"round": r, "overrides": {...}, "probes": [{"frames": F}, ...]}, states in more{r}.npz), until "end".
    A round on constants already loaded reuses that module: its kernels are compiled already. A round with
    "source" runs that text instead (a candidate repair), in a module of its own."""
    import numpy as np

    write_json("ready.json", {})
    for line in sys.stdin:
        if line.strip() in ("", "end"):
            return
        ask = json.loads(line)
        r, overrides = ask["round"], ask["overrides"]
        name = json.dumps(overrides, sort_keys=True)
        other = ask.get("source")  # a candidate repair: another text, loaded afresh and not kept
        if other is not None or name not in loaded:
            try:
                text, filename = (other, f"candidate{r}.py") if other is not None else (source, "submission.py")
                update = getattr(load(text, f"submission_more{r}", overrides, filename)[0], "update", None)
            except BaseException as exc:
                write_json(f"done{r}.json", {"error": _tail(exc)})
                continue
            if other is None:
                loaded[name] = update
        update = update if other is not None else loaded[name]
        if callable(update):
            with np.load(f"more{r}.npz") as data:
                run_probes(update, ask["probes"], dict(data), f"m{r}_", fields, copy, ti)
        write_json(f"done{r}.json", {} if callable(update) else {"error": "no update()"})


def main(job_path):
    with open(job_path) as fh:
        job = json.load(fh)
    import numpy as np

    ti = start_taichi()
    copy = state_kernel(ti)
    with open("submission.py", encoding="utf-8", errors="replace") as fh:
        source = fh.read()
    report = {"variants": {}}
    data = np.load("probes.npz")
    fields, loaded = {}, {}  # loaded: each variant's update() by its overrides, for serve()
    for vi, variant in enumerate(job["variants"]):
        if vi == job.get("pause_after"):  # the parent judges the first variants, then says whether to go on
            write_json("paused.json", {})
            if sys.stdin.readline().strip() != "go":
                break
        try:
            module, done = load(source, f"submission_{vi}", variant["overrides"])
        except BaseException as exc:  # SyntaxError, ImportError, SystemExit, anything
            if vi == 0:
                write_json("module.json", {"error": _tail(exc), "kind": type(exc).__name__})
                return
            report["variants"][variant["name"]] = {"error": _tail(exc)}
            write_json("module.json", report)
            continue
        update = getattr(module, "update", None)
        report["variants"][variant["name"]] = {"applied": done}
        if vi == 0:
            position = getattr(module, "position", None)
            try:
                position = np.asarray(position, dtype=float).tolist() if position is not None else None
            except (TypeError, ValueError):
                position = "unreadable"
            report.update(position=position, has_update=callable(update))
            report["constants"] = {n: _number(getattr(module, n)) for n in CONSTANTS if hasattr(module, n)}
        write_json("module.json", report)
        if not callable(update):
            if vi == 0:
                return
            continue
        loaded.setdefault(json.dumps(variant["overrides"], sort_keys=True), update)
        run_probes(update, variant["probes"], data, f"{vi}_", fields, copy, ti)
    if job.get("serve"):
        serve(source, loaded, fields, copy, ti)


if __name__ == "__main__":
    main(sys.argv[1])
    # everything is written (each file whole, by os.replace): leave without Python's and Taichi's teardown, in
    # which Taichi now and then crashes (SIGSEGV; seen with a file that defines no update())
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)
