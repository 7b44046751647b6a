"""Mutants generated from the reference solutions, in the way of mutmut: every operator swapped, every constant
written as its literal value, dt and h raised or rooted, whole-number constants changed (loop bounds, indices,
`== 0` against `== 1`), and every statement of update() and force() deleted, one change per mutant.

Each mutant is judged apart from the checker: it runs beside the reference solution itself (the file, not the
checker's NumPy answer key) in the app's own situations, and it is *equivalent* if it does the same there to
EQUAL. The situations are the app's: the task's start with its pins, a knot held by the mouse away from rest,
a knot dragged onto its neighbour (l = 0), random pins of every value the app writes, each constant changed
alone, and the net at another, non-square size.
An equivalent mutant must pass the checker; any other must fail it.

`python tests/generate.py [N]` prints the counts per task (N mutants drawn a task, all by default) for
docs/checker.md; tests/test_generated.py runs a sample. Task 1 is left out: its update() is `pass`, and its star
is data, not code.
"""

import ast
import copy
import os
import random
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
from exercises.checker.repair import COMPARES, SWAPS  # noqa: E402  the repair runs these operators backwards

TASKS = (2, 3, 4, 5, 6, 7, 8)
EQUAL = 1e-9  # relative to how far the state moved: the same arithmetic up to its order
CONSTANTS = ("k", "c", "m", "l0", "h", "dt")
FUNCTIONS = ("update", "force")
CHANGE = {"k": 1.3, "c": 1.7, "m": 1.45, "l0": 1.2, "h": 1.25, "dt": 0.6}  # the judge's constants, one at a time


def solution(task):
    with open(os.path.join(ROOT, "exercises", "solutions", f"task{task}.py"), encoding="utf-8") as fh:
        return fh.read()


# ---- the generator --------------------------------------------------------------------------------------------


def _sites(tree):
    """The nodes a mutation may touch: inside update() and force(), and task 8's SPRINGS table."""
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name in FUNCTIONS:
            yield from ast.walk(node)
        if isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "SPRINGS" for t in node.targets):
            yield from ast.walk(node.value)


def _values(tree):
    """The module's top-level numeric constants, as written."""
    from exercises.checker.repair import constants_of

    return constants_of(tree)


def mutants(task):
    """[(description, source)] of every one-change mutant of the task's solution."""
    text = solution(task)
    tree = ast.parse(text)
    values = _values(tree)
    sites = list(_sites(tree))
    out = []
    for index, original in enumerate(sites):
        for change in _changes(task, values):
            if not _applies(change, original):
                continue
            mutated = copy.deepcopy(tree)
            node = list(_sites(mutated))[index]
            what = change(node, mutated)
            if what:
                ast.fix_missing_locations(mutated)
                out.append((f"task{task} {what} (line {getattr(node, 'lineno', '?')})", ast.unparse(mutated) + "\n"))
    unique, seen = [], {ast.unparse(tree)}
    for name, source in out:
        if source.strip() not in seen:
            seen.add(source.strip())
            unique.append((name, source))
    return unique


def _applies(change, node):
    """Whether `change` would change this node (tried on a copy of the node alone; a deletion on a statement)."""
    if change.__name__ == "delete":
        return isinstance(node, (ast.Assign, ast.AugAssign, ast.Expr))
    return change(copy.deepcopy(node), None) is not None


def _changes(task, values):
    def swap(node, _):
        if isinstance(node, ast.BinOp) and type(node.op) in SWAPS:
            old = type(node.op)
            node.op = SWAPS[old]()
            return f"{old.__name__} -> {type(node.op).__name__}"
        return None

    def compare(node, _):
        if isinstance(node, ast.Compare) and len(node.ops) == 1 and type(node.ops[0]) in COMPARES:
            old = type(node.ops[0])
            node.ops = [COMPARES[old]()]
            return f"{old.__name__} -> {type(node.ops[0]).__name__}"
        return None

    def literal(node, _):
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Load) and node.id in values and node.id in CONSTANTS:
            return _replace(node, ast.Constant(values[node.id]), f"{node.id} written as {values[node.id]}")
        return None

    def power(node, _):
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Load) and node.id in ("dt", "h"):
            return _replace(node, ast.BinOp(ast.Name(node.id, ast.Load()), ast.Pow(), ast.Constant(2)), f"{node.id}**2")
        return None

    def root(node, _):
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Load) and node.id in ("dt", "h"):
            return _replace(
                node, ast.BinOp(ast.Name(node.id, ast.Load()), ast.Pow(), ast.Constant(0.5)), f"sqrt({node.id})"
            )
        return None

    def number(node, _):
        if isinstance(node, ast.Constant) and type(node.value) is int and node.value in (0, 1, 2):
            new = {0: 1, 1: 0, 2: 1}[node.value]
            old = node.value
            node.value = new
            return f"{old} -> {new}"
        return None

    def delete(node, tree):
        for parent in ast.walk(tree):
            for name in ("body", "orelse"):
                block = getattr(parent, name, None)
                if (
                    isinstance(block, list)
                    and node in block
                    and isinstance(node, (ast.Assign, ast.AugAssign, ast.Expr))
                ):
                    block[block.index(node)] = ast.Pass()
                    return f"statement deleted: {ast.unparse(node)[:40]}"
        return None

    return (swap, compare, literal, power, root, number, delete)


def _replace(node, new, what):
    """Turn `node` (a Name) into `new` in place, keeping its place in the tree."""
    node.__class__ = new.__class__
    node.__dict__.update(new.__dict__)
    return what


# ---- the judge ------------------------------------------------------------------------------------------------


def situations(task, seed=3):
    """The judge's variants: the app's situations (exercises/checker/job.py Variant and Probe)."""
    sys.path.insert(0, ROOT)
    from exercises.checker.answer_key import RESIZED, key_for
    from exercises.checker.job import Probe, Variant
    from exercises.checker.probes import held_probes
    from sim import build
    from sim.setup.settings import STAR
    from sim.setup.topology import start_positions

    rng = np.random.default_rng(seed)
    star = np.array(STAR, float)
    if task == 2:
        none = np.zeros(6, int)
        moved = star + rng.uniform(-30, 30, star.shape)
        probes = [Probe("start", star, 0 * star, none, 60), Probe("dragged", moved, 0 * star, none, 3)]
        return [Variant("written", {}, probes), Variant("dt", {"dt": 1 / 47}, probes)]
    key = key_for(task)
    cfg = build(str(task))
    start = start_positions(cfg)
    fixed = np.zeros(len(start), int)
    fixed[list(cfg.fixed_indices)] = 1
    drag = start.copy()
    held = fixed.copy()
    i = len(start) // 2 if task > 3 else 1
    held[i] = 2
    drag[i] = drag[i] + (3.0 if task > 3 else 10.0)  # the mouse's knot, away from where it hung
    meet = start.copy()
    j = 2 if task > 3 else 0
    meet[j] = meet[1]  # a knot dragged onto its neighbour: l = 0
    base = [Probe("start", start, 0 * start, fixed, 20), Probe("drag", drag, 0 * start, held, 5)]
    base.append(Probe("meet", meet, 0 * start, fixed, 3))
    base += held_probes(key, key.stencil(), rng)
    out = [Variant("written", {}, base)]
    names = [n for n in key.names if n in CHANGE]
    for name in names:
        value = {"dt": key.dt, "k": key.k, "c": key.c, "m": key.m, "l0": key.rest, "h": key.rest}[name]
        out.append(Variant(f"{name} changed", {name: value * CHANGE[name]}, base))
    if "g" in key.names:
        out.append(Variant("g changed", {"g": tuple(1.3 * x for x in key.g)}, base))
    if key.net:
        sized = held_probes(key, key.stencil(RESIZED), rng)
        out.append(Variant("resized", {"NI": RESIZED[0], "NJ": RESIZED[1]}, sized))
    return out


def trajectories(path, plan):
    from exercises.checker import job

    run = job.run(path, plan, timeout=60)
    return run


def same(run, reference):
    """True when the run did what the reference did in every situation (an error counts as different)."""
    if run.errors or run.module.get("error") or set(run.results) != set(reference.results):
        return False
    for key, (x, v) in reference.results.items():
        xm, vm = run.results[key]
        if xm.shape != x.shape or not (np.isfinite(xm).all() and np.isfinite(vm).all()):
            return False
        for a, b in ((xm, x), (vm, v)):
            moved = np.abs(b - b[0]).max() + 1e-12 * max(np.abs(b).max(), 1.0)
            if np.abs(a - b).max() > EQUAL * moved:
                return False
    return True


def judged(task, count=None, seed=0):
    """[(name, source, equivalent)] of the task's mutants (a seeded draw of `count`), each judged beside the
    reference solution."""
    all_ = mutants(task)
    if count is not None and count < len(all_):
        all_ = random.Random(seed).sample(all_, count)
    plan = situations(task)
    with tempfile.TemporaryDirectory() as work:
        ref_path = os.path.join(work, "reference.py")
        with open(ref_path, "w") as fh:
            fh.write(solution(task))
        reference = trajectories(ref_path, plan)
        assert not reference.errors and reference.results, reference.errors
        out = []
        for name, source in all_:
            path = os.path.join(work, "mutant.py")
            with open(path, "w") as fh:
                fh.write(source)
            out.append((name, source, same(trajectories(path, plan), reference)))
    return out


GENERIC = {
    "behaviour.off",
    "behaviour.shrunk",
    "forces.unexplained",
    "forces.unexplained.shrunk",
    "probe.unusable",
    "measure.failed",
    "shrunk.unsupported",
}  # they say where, not why
LOCATED = "behaviour.shrunk"  # the smallest situation where the file differs: it locates the mistake
RAISED = "probe.raised"  # a file that raises: named by its exception and line, counted apart too


def verdicts(task, count=None, seed=0):
    """Per mutant: (name, equivalent, the checker's status, its first failing cause, how many items failed)."""
    from exercises.checker import check

    rows = []
    with tempfile.TemporaryDirectory() as work:
        for name, source, equivalent in judged(task, count, seed):
            path = os.path.join(work, "sub.py")
            with open(path, "w") as fh:
                fh.write(source)
            result = check(task, path)
            failed = [t["cause"] for t in result["tests"] if t["status"] != "pass"]
            rows.append((name, equivalent, result["status"], failed[0] if failed else "", len(failed), failed))
    return rows


def counts(rows):
    eq = [r for r in rows if r[1]]
    wrong = [r for r in rows if not r[1]]
    return dict(
        generated=len(rows),
        equivalent=len(eq),
        failing=sum(r[2] != "pass" for r in wrong),
        false_passes=sum(r[2] == "pass" for r in wrong),
        false_fails=sum(r[2] != "pass" for r in eq),
        named=sum(r[2] != "pass" and r[3] not in GENERIC for r in wrong),
        raised=sum(r[3] == RAISED for r in wrong),
        several=sum(r[4] > 1 for r in wrong),  # more than one item failed: a cascade, or two mistakes
        located=sum(r[2] != "pass" and LOCATED in r[5] for r in wrong),
        named_or_located=sum(r[2] != "pass" and (r[3] not in GENERIC or LOCATED in r[5]) for r in wrong),
    )


if __name__ == "__main__":  # docs/checker.md's table
    os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")
    sys.path.insert(0, ROOT)
    import argparse

    parser = argparse.ArgumentParser(description="docs/checker.md's table of generated mutants")
    parser.add_argument("count", nargs="?", type=int, help="mutants drawn a task (default: all)")
    parser.add_argument("tasks", nargs="*", type=int, choices=TASKS, metavar="TASK", help="default: every task")
    args = parser.parse_args()
    count, tasks = args.count, args.tasks or TASKS
    for task in tasks:
        rows = verdicts(task, count)
        print(f"task {task}: {counts(rows)}", flush=True)
        for name, equivalent, status, cause, *_ in rows:
            if (status == "pass") != equivalent:
                print(f"  {'FALSE PASS' if status == 'pass' else 'FALSE FAIL'}: {name} ({status} {cause})", flush=True)
