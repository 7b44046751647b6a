"""For the teacher, the smallest repair: one edit of the student's own code that makes the file behave like the
answer key in every situation tried. The error model is the mutation generator's operators run backwards
(tests/generate.py makes mistakes with them): an operator swapped back (+ −, × ÷, == !=, < ≤, < >), a literal
given its constant's name, dt² or √dt back to dt, a whole number changed by one, a unary minus taken away.

Each candidate is a new text of the file, run in the check's own child (job.Ask with source=): a module of its
own, so each costs a compile there; the search stops after BUDGET seconds. It is a hint for the
class report, never the verdict, and never on the student's screen (a repair gives the answer away).
"""

import ast
import copy
import os
import time

from .answer_key import key_for
from .situations import Situation, ladder

# s: the wall time the search may take, a file (BIYON_REPAIR_BUDGET: a test that asserts what the search finds,
# not how fast, on a machine that other work slows down)
BUDGET = float(os.environ.get("BIYON_REPAIR_BUDGET", "8"))
MOST = 80  # candidates tried at the most
FUNCTIONS = ("update", "force")
SWAPS = {ast.Add: ast.Sub, ast.Sub: ast.Add, ast.Mult: ast.Div, ast.Div: ast.Mult}
COMPARES = {ast.Eq: ast.NotEq, ast.NotEq: ast.Eq, ast.Lt: ast.LtE, ast.LtE: ast.Lt, ast.Gt: ast.GtE,
            ast.GtE: ast.Gt}  # fmt: skip
FLIPS = {ast.Lt: ast.Gt, ast.Gt: ast.Lt, ast.LtE: ast.GtE, ast.GtE: ast.LtE}
CONSTANTS = ("k", "c", "m", "l0", "h", "dt")


def _kernel_like(node):
    """update(), force(), and any function that Taichi compiles (@ti.kernel, @ti.func) the student wrote."""
    if not isinstance(node, ast.FunctionDef):
        return False
    return node.name in FUNCTIONS or any("ti" in ast.unparse(d) for d in node.decorator_list)


def _sites(tree):
    """Every node an edit may touch: inside the compiled functions, and in task 8's SPRINGS table."""
    for node in tree.body:
        if _kernel_like(node):
            yield from ast.walk(node)
        if isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "SPRINGS" for t in node.targets):
            yield from ast.walk(node.value)


def constants_of(tree):
    """{name: value} of the module's top-level float constants, as written (tests/generate.py's too)."""
    out = {}
    for node in tree.body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name):
            try:
                value = ast.literal_eval(node.value)
            except ValueError:
                continue
            if isinstance(value, float):
                out[node.targets[0].id] = value
    return out


def _constants(tree):
    """{value: name} of the handout's constants: a literal with one of these values may be given its name."""
    return {value: name for name, value in constants_of(tree).items() if name in CONSTANTS}


def _changes(node, names):
    """[new node] of each single change to `node` itself."""
    out = []
    if isinstance(node, ast.BinOp) and type(node.op) in SWAPS:
        out.append(ast.BinOp(node.left, SWAPS[type(node.op)](), node.right))
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow) and isinstance(node.left, ast.Name):
        if node.left.id in ("dt", "h"):
            out.append(ast.Name(node.left.id, ast.Load()))
    if (isinstance(node, ast.BinOp) and isinstance(node.op, ast.Mult) and isinstance(node.left, ast.Name)
            and isinstance(node.right, ast.Name) and node.left.id == node.right.id == "dt"):  # fmt: skip
        out.append(ast.Name("dt", ast.Load()))
    if isinstance(node, ast.Compare) and len(node.ops) == 1:
        for table in (COMPARES, FLIPS):
            if type(node.ops[0]) in table:
                out.append(ast.Compare(node.left, [table[type(node.ops[0])]()], node.comparators))
    if isinstance(node, ast.Constant) and type(node.value) is float and node.value in names:
        out.append(ast.Name(names[node.value], ast.Load()))
    if isinstance(node, ast.Constant) and type(node.value) is int and node.value in (0, 1, 2):
        for new in {0: (1,), 1: (0, 2), 2: (1,)}[node.value]:
            out.append(ast.Constant(new))
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        out.append(node.operand)
    return out


class _Swap(ast.NodeTransformer):
    def __init__(self, target, new):
        self.target, self.new = target, new

    def generic_visit(self, node):
        if node is self.target:
            return self.new
        return super().generic_visit(node)


def candidates(source):
    """[(line, was, now, text)] of every one-edit repair of the file's kernels, in the order of their lines."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return []
    names = _constants(tree)
    out, seen = [], {ast.unparse(tree)}
    for index, node in enumerate(_sites(tree)):
        for new in _changes(node, names):
            edited = copy.deepcopy(tree)
            target = list(_sites(edited))[index]
            _Swap(target, copy.deepcopy(new)).visit(edited)
            text = ast.unparse(ast.fix_missing_locations(edited))
            if text in seen:
                continue
            seen.add(text)
            out.append((node.lineno, ast.get_source_segment(source, node) or ast.unparse(node), ast.unparse(new),
                        text + "\n"))  # fmt: skip
    return out


def find(ctx, ask, methods, counter):
    """The first candidate, in the order of the file's lines, that behaves like the answer key (one of
    `methods`: [(method, damper)]) in the shrink's situations of the counterexample's own variant first, then at
    the handout's dt (with the written variant's own probes) and at the tiny one: {"line", "was", "now"}, or
    None."""
    from .behaviour import model_of
    from .differs import first
    from .shrink import _key_runs, _variants

    key = key_for(ctx.task)
    moving = [1] if key.task == 3 else None
    plan = next((v for v in ctx.variants if v.name == "written"), None)
    rounds = []
    for name, overrides, k, shape, measuring in _variants(ctx, key):
        if name not in ("small-dt", "written", counter.variant):
            continue
        st = key.stencil(shape)
        sits = ladder(k, st, not measuring)
        if name == "written" and plan is not None:
            sits += [Situation("probe", p) for p in plan.probes if len(p.x0) == st.n and p.frames <= 3]
        rounds.append((name, overrides, k, st, sits, measuring))
    rounds.sort(key=lambda r: r[0] != counter.variant)  # where it differed first: most candidates fail there
    models, keys = {}, {}  # the answer key's runs, by round and method: the same for every candidate
    start = time.perf_counter()
    for line, was, now, text in candidates(ctx.source)[:MOST]:
        if time.perf_counter() - start > BUDGET or ask.dead:
            return None
        for name, overrides, k, st, sits, measuring in rounds:
            gots = ask(overrides, [s.probe for s in sits], source=text)
            if gots is None or any(g is None for g in gots):
                break
            fine = False
            for method, damper in methods:
                if (name, method, damper) not in keys:
                    if (name, damper) not in models:
                        models[name, damper] = model_of(k, st, damper)
                    keys[name, method, damper] = _key_runs(models[name, damper], method, k, sits, moving)
                if first(k, sits, keys[name, method, damper], gots, measuring) is None:
                    fine = True
                    break
            if not fine:
                break
        else:
            return {"line": line, "was": was, "now": now}
    return None
