"""The mutation corpus: mutants of every reference solution (tasks 2–8), each with the items it may fail (its own
terms), and correct alternatives that must pass. Used by tests/test_mutants.py and `python tests/mutants.py`
(which prints the README's figures)."""

import functools
import math
import os
import re
from dataclasses import dataclass

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOLUTIONS = os.path.join(ROOT, "exercises", "solutions")

CONSTANTS = {2: ["dt"], 3: ["dt", "l0", "k", "m"], 4: ["dt", "l0", "k", "m"], 5: ["dt", "l0", "k", "m", "g"]}
CONSTANTS.update({6: CONSTANTS[5] + ["c"], 7: CONSTANTS[5] + ["c"], 8: ["dt", "h", "k", "m", "g", "c"]})
OWN = {  # a constant's own items (the whole trajectory may fail with any of them)
    "dt": {"item.update", "item.turn"},
    "k": {"item.spring"},
    "l0": {"item.spring"},
    "h": {"item.spring"},
    "m": set(),
    "g": {"item.gravity"},
    "c": {"item.damper"},
}
HANDOUT = {"dt": "1.0 / 60.0", "k": "300.0", "l0": "30.0", "h": "1.0", "m": "1.0", "c": "5.0"}


@dataclass
class Mutant:
    id: str
    task: int
    text: str
    own: set  # item-id prefixes that may fail; at least one besides the trajectory must


def solution(task):
    with open(os.path.join(SOLUTIONS, f"task{task}.py")) as fh:
        return fh.read()


def _sub(text, old, new, count=0):
    assert old in text, f"mutation anchor missing: {old!r}"
    return text.replace(old, new) if count == 0 else text.replace(old, new, count)


def _set_constant(text, name, fn):
    pattern = re.compile(rf"^{name} = (.*?)(\s*#.*)?$", re.M)
    match = pattern.search(text)
    assert match, name
    value = eval(match.group(1), {"math": math})  # the solutions' own literals
    new = fn(value)
    return text[: match.start(1)] + repr(new) + text[match.end(1) :]


def _literal(task, text, name):
    """The constant's handout value written in its place inside the functions (module lines stay)."""
    if task == 2:
        return _sub(text, "math.pi * dt", "math.pi / 60.0")
    if name == "g":
        value = "[0.0, -9.8, 0.0]" if task == 8 else "[0.0, -980.0]"
        return _sub(text, "ti.Vector(g)", f"ti.Vector({value})")
    lines = text.split("\n")
    body = False
    for n, line in enumerate(lines):
        if line.startswith(("@ti.", "def ", "SPRINGS")):
            body = True
        if body and line.startswith(" ") and not line.lstrip().startswith(('"""', "#")):
            code, sep, comment = line.partition("#")
            lines[n] = re.sub(rf"\b{name}\b", f"({HANDOUT[name]})", code) + sep + comment
    out = "\n".join(lines)
    assert out != text, (task, name)
    return out


# (task, id, old, new, own) for the hand-written mutations
EDITS = []
for t in (4, 5):
    EDITS += [
        (t, "spring sign", "return -k * (l - l0) * e", "return k * (l - l0) * e", {"item.spring"}),
        (t, "no normalisation", "e = d / l if l > 0 else d * 0", "e = d", {"item.spring"}),
        (t, "no spring from i-1", "f += force(position[i - 1], position[i])", "pass", {"item.spring"}),
        (t, "no spring from i+1", "f += force(position[i + 1], position[i])", "pass", {"item.spring"}),
        (t, "f times m", "acc[i] = f / m", "acc[i] = f * m", {"item.mass"}),
    ]
for t in (6, 7):
    EDITS += [
        (t, "spring sign", "return -k * (l - l0) * e - c", "return k * (l - l0) * e - c", {"item.spring"}),
        (t, "damper sign", "- c * (v1 - v0)", "+ c * (v1 - v0)", {"item.damper"}),
        (t, "no damper", " - c * (v1 - v0)", "", {"item.damper"}),
        (t, "absolute damper", "- c * (v1 - v0)", "- c * v1", {"item.damper"}),
        (t, "no normalisation", "e = d / l if l > 0 else d * 0", "e = d", {"item.spring"}),
        (
            t,
            "no spring from i-1",
            "f += force(position[i - 1], position[i], velocity[i - 1], velocity[i])",
            "pass",
            {"item.spring"},
        ),  # fmt: skip
        (t, "f times m", "acc[i] = f / m", "acc[i] = f * m", {"item.mass"}),
    ]
for t in (5, 6, 7):
    EDITS += [
        (t, "no gravity", " + ti.Vector(g)", "", {"item.gravity"}),
        (t, "gravity as a force, divided by m", "f / m + ti.Vector(g)", "(f + ti.Vector(g)) / m", {"item.mass"}),
        (t, "gravity axis", "g = (0.0, -980.0)", "g = (-980.0, 0.0)", {"item.gravity", "item.constants"}),
    ]
for t in (4, 5, 6):
    EDITS += [
        # with springs alone (task 4) −a reads as a flipped spring, and the message names both causes
        (
            t,
            "v update sign",
            "velocity[i] += acc[i] * dt",
            "velocity[i] -= acc[i] * dt",
            {"item.update"} | ({"item.spring"} if t == 4 else set()),
        ),  # fmt: skip
        (t, "dt missing in v", "velocity[i] += acc[i] * dt", "velocity[i] += acc[i]", {"item.update"}),
        (t, "dt missing in p", "position[i] += velocity[i] * dt", "position[i] += velocity[i]", {"item.update"}),
        (
            t,
            "dt twice in p",
            "position[i] += velocity[i] * dt",
            "position[i] += velocity[i] * dt * dt",
            {"item.update"},
        ),
        (t, "dt twice in v", "velocity[i] += acc[i] * dt", "velocity[i] += acc[i] * dt * dt", {"item.update"}),
    ]
EDITS += [
    (3, "spring sign", "fs = -k * x", "fs = k * x", {"item.spring"}),
    (3, "no normalisation", "e = d / l if l > 0 else d * 0", "e = d", {"item.spring"}),
    (3, "f times m", "a = f / m", "a = f * m", {"item.mass"}),
    (3, "dt missing in v", "velocity[1] + a * dt", "velocity[1] + a", {"item.update"}),
    (3, "dt missing in p", "position[1] + velocity[1] * dt", "position[1] + velocity[1]", {"item.update"}),
    (
        3,
        "x before v (forward Euler is accepted, dt twice is not)",
        "position[1] + velocity[1] * dt",
        "position[1] + velocity[1] * dt * dt",
        {"item.update"},
    ),  # fmt: skip
    (
        7,
        "heun: v overwritten first",
        "            position[i] += 0.5 * (v0 + v1) * dt",
        "            velocity[i] = v1\n            position[i] += 0.5 * (velocity[i] + velocity[i]) * dt",
        {"item.update"},
    ),  # fmt: skip
    (
        7,
        "heun: the half missing",
        "position[i] += 0.5 * (v0 + v1) * dt",
        "position[i] += (v0 + v1) * dt",
        {"item.update"},
    ),  # fmt: skip
    (7, "heun: forward Euler", "position[i] += 0.5 * (v0 + v1) * dt", "position[i] += v0 * dt", {"item.update"}),
    (7, "heun: dt missing in v", "v1 = v0 + acc[i] * dt", "v1 = v0 + acc[i]", {"item.update"}),
    (8, "spring sign", "return -k * (l - rest) * e", "return k * (l - rest) * e", {"item.spring"}),
    (8, "damper sign", "- c * (v1 - v0)", "+ c * (v1 - v0)", {"item.damper"}),
    (8, "no damper", " - c * (v1 - v0)", "", {"item.damper"}),
    (8, "absolute damper", "- c * (v1 - v0)", "- c * v1", {"item.damper"}),
    (8, "no normalisation", "e = d / l if l > 0 else d * 0", "e = d", {"item.spring"}),
    (8, "no gravity", " + ti.Vector(g)", "", {"item.gravity"}),
    (8, "gravity along z", "g = (0.0, -9.8, 0.0)", "g = (0.0, 0.0, -9.8)", {"item.gravity", "item.constants"}),
    (8, "gravity along x", "g = (0.0, -9.8, 0.0)", "g = (-9.8, 0.0, 0.0)", {"item.gravity", "item.constants"}),
    (8, "gravity as a force, divided by m", "f / m + ti.Vector(g)", "(f + ti.Vector(g)) / m", {"item.mass"}),
    (8, "f times m", "acc[me] = f / m", "acc[me] = f * m", {"item.mass"}),
    (
        8,
        "no structural",
        "[(0, 1, h), (1, 0, h), (0, -1, h), (-1, 0, h)]  # structural\n    + ",
        "",
        {"item.spring.structural"},
    ),  # fmt: skip
    (
        8,
        "no shear",
        "    + [(1, 1, math.sqrt(2) * h), (1, -1, math.sqrt(2) * h), (-1, 1, math.sqrt(2) * h), (-1, -1, math.sqrt(2) * h)]\n",
        "",
        {"item.spring.shear"},
    ),  # fmt: skip
    (
        8,
        "no bending",
        "    + [(0, 2, 2 * h), (2, 0, 2 * h), (0, -2, 2 * h), (-2, 0, 2 * h)]  # bending\n",
        "",
        {"item.spring.bending"},
    ),  # fmt: skip
    (
        8,
        "shear rest h",
        "(1, 1, math.sqrt(2) * h), (1, -1, math.sqrt(2) * h), (-1, 1, math.sqrt(2) * h), (-1, -1, math.sqrt(2) * h)",
        "(1, 1, h), (1, -1, h), (-1, 1, h), (-1, -1, h)",
        {"item.spring.shear"},
    ),  # fmt: skip
    (
        8,
        "bending rest h",
        "[(0, 2, 2 * h), (2, 0, 2 * h), (0, -2, 2 * h), (-2, 0, 2 * h)]",
        "[(0, 2, h), (2, 0, h), (0, -2, h), (-2, 0, h)]",
        {"item.spring.bending"},
    ),  # fmt: skip
    (8, "one direction missing (0, -1)", "(0, -1, h), ", "", {"item.spring.structural"}),
    (8, "one direction missing (-2, 0)", ", (-2, 0, 2 * h)]", "]", {"item.spring.bending"}),
    (8, "dt missing in v", "velocity[n] += acc[n] * dt", "velocity[n] += acc[n]", {"item.update"}),
    (8, "v update sign", "velocity[n] += acc[n] * dt", "velocity[n] -= acc[n] * dt", {"item.update"}),
    (
        2,
        "in-place rotation",
        "            position[i] = ti.Vector([cos_t * p[0] + sin_t * p[1], -sin_t * p[0] + cos_t * p[1]])",
        "            position[i][0] = cos_t * p[0] + sin_t * p[1]\n            position[i][1] = -sin_t * position[i][0] + cos_t * p[1]",
        {"item.turn.matrix", "item.turn.size"},
    ),  # fmt: skip
    (
        2,
        "counter-clockwise",
        "-sin_t * p[0] + cos_t * p[1]",
        "sin_t * p[0] + cos_t * p[1]])\n            position[i] = ti.Vector([cos_t * p[0] - sin_t * p[1], position[i][1]",
        {"item.turn.matrix"},
    ),  # fmt: skip
    (2, "degrees", "2.0 * math.pi * dt", "360.0 * dt", {"item.turn.matrix"}),
]


def _times(f, v):
    return tuple(f * x for x in v) if isinstance(v, tuple) else f * v


def corpus():
    out = []
    for task, names in CONSTANTS.items():
        text = solution(task)
        for name in names:
            own = {"item.constants"} | OWN[name]
            factors = [0.5, 2.0] if name != "g" else [0.5, 2.0, -1.0]
            for f in factors:
                fn = functools.partial(_times, f)
                out.append(Mutant(f"task{task} {name} ×{f:g}", task, _set_constant(text, name, fn), own))
            lit_own = {"item.constants", "item.turn.dt"} | ({"item.mass"} if name == "m" else set())
            out.append(Mutant(f"task{task} literal {name}", task, _literal(task, text, name), lit_own))
    for task, ident, old, new, own in EDITS:
        out.append(Mutant(f"task{task} {ident}", task, _sub(solution(task), old, new), own))
    return out


NUMPY_TASK6 = """
import numpy as np

dt = 1.0 / 60.0
l0 = 30.0
k = 300.0
m = 1.0
g = (0.0, -980.0)
c = 5.0
position = [(0.0, 80.0), (47.02, -64.72), (-76.08, 24.72), (76.08, 24.72), (-47.02, -64.72), (0.0, 80.0)]


def update(position, velocity, fixed):
    x, v, pin = position.to_numpy(), velocity.to_numpy(), fixed.to_numpy()
    d = x[1:] - x[:-1]
    l = np.linalg.norm(d, axis=1, keepdims=True)
    e = np.divide(d, l, out=np.zeros_like(d), where=l > 0)
    f = -k * (l - l0) * e - c * (v[1:] - v[:-1])  # on each segment's second point
    total = np.zeros_like(x)
    total[1:] += f
    total[:-1] -= f
    a = total / m + np.array(g)
    free = pin == 0
    v[free] += a[free] * dt
    x[free] += v[free] * dt
    position.from_numpy(x)
    velocity.from_numpy(v)
"""

NUMPY_TASK7_HEAD = (
    NUMPY_TASK6.split("def update")[0]
    + """

def accel(x, v):
    d = x[1:] - x[:-1]
    l = np.linalg.norm(d, axis=1, keepdims=True)
    e = np.divide(d, l, out=np.zeros_like(d), where=l > 0)
    f = -k * (l - l0) * e - c * (v[1:] - v[:-1])
    total = np.zeros_like(x)
    total[1:] += f
    total[:-1] -= f
    return total / m + np.array(g)


def update(position, velocity, fixed):
    x, v, free = position.to_numpy(), velocity.to_numpy(), fixed.to_numpy() == 0
"""
)
NUMPY_TASK7_TAIL = """    x[free], v[free] = xn[free], vn[free]
    position.from_numpy(x)
    velocity.from_numpy(v)
"""
VERLET_7 = (
    NUMPY_TASK7_HEAD
    + """    a = accel(x, v) * free[:, None]  # velocity Verlet, the handout's Verlet ("famous for Mario's jump")
    xn = x + v * dt + a * dt * dt / 2
    a1 = accel(np.where(free[:, None], xn, x), v + a * dt)
    vn = v + (a + a1) * dt / 2
"""
    + NUMPY_TASK7_TAIL
)
GILL_7 = (
    NUMPY_TASK7_HEAD
    + """    r = np.sqrt(2.0)  # Runge-Kutta-Gill, in Gill's own low-storage form
    y = np.concatenate([x, v])
    q = np.zeros_like(y)
    mask = np.concatenate([free, free])[:, None]

    def slope(y):
        n = len(x)
        return np.where(mask, np.concatenate([y[n:], accel(y[:n], y[n:])]), 0.0)

    for ca, cb, cc in ((0.5, 2.0, 0.5), (1 - 1 / r, 1.0, 1 - 1 / r), (1 + 1 / r, 1.0, 1 + 1 / r)):
        kk = dt * slope(y)
        step = ca * (kk - cb * q)
        y, q = y + step, q + 3 * step - cc * kk
    y = y + (dt * slope(y) - 2 * q) / 6
    xn, vn = y[: len(x)], y[len(x) :]
"""
    + NUMPY_TASK7_TAIL
)

IMPROVED_EULER_7 = (
    7,
    """            v0 = velocity[i]  # v(t), kept for the average
            v1 = v0 + acc[i] * dt  # v(t + dt) = v(t) + a(t) dt
            position[i] += 0.5 * (v0 + v1) * dt  # p(t + dt) = p(t) + (v(t) + v(t + dt)) dt / 2
            velocity[i] = v1""",
    """            half = velocity[i] + acc[i] * dt / 2  # improved Euler: v(t + dt/2)
            position[i] += half * dt
            velocity[i] += acc[i] * dt""",
)


def kind(mutant):
    """The mistake without its task: "k ×2", "spring sign"."""
    return mutant.id.split(" ", 1)[1]


# BIYON_EVERY_TASK=1: the suite runs every case of a per-task list on every task it fits, not only the ends
EVERY_TASK = os.environ.get("BIYON_EVERY_TASK") == "1"


def ends(cases, kind_of, task_of, every=None, keep=()):
    """The suite's draw of a list of cases by kind and task: each kind on one task, the first that has it and the
    last by turns (the kinds in the list's order: the even ones first, the odd ones last; a kind on one task,
    there), so that both ends of the course are drawn and no kind twice, and the cases in `keep` (the fast
    tier's); every case with `every` (default: BIYON_EVERY_TASK=1)."""
    if EVERY_TASK if every is None else every:
        return list(cases)
    tasks = {}
    for c in cases:
        tasks.setdefault(kind_of(c), []).append(task_of(c))
    pick = {k: (min if n % 2 == 0 else max)(ts) for n, (k, ts) in enumerate(tasks.items())}
    return [c for c in cases if task_of(c) == pick[kind_of(c)] or c in keep]


def drawn(mutants, every=None):
    """The suite's draw of the corpus: each kind of mistake on one task, its first and its last by turns (ends).
    The whole corpus is a study, `python tests/mutants.py` (docs/checker.md)."""
    return ends(mutants, kind, lambda m: m.task, every)


def alternatives():
    """(id, task, text) of correct files that must pass."""
    out = [("task6 numpy update()", 6, NUMPY_TASK6)]
    task, old, new = IMPROVED_EULER_7
    out.append(("task7 improved Euler", task, _sub(solution(task), old, new)))
    out.append(("task7 velocity Verlet", 7, VERLET_7))
    out.append(("task7 Runge-Kutta-Gill", 7, GILL_7))
    out.append(("task4 equivalent algebra", 4, _sub(solution(4), "return -k * (l - l0) * e", "return k * (l0 - l) * d / l if l > 0 else d * 0")))  # fmt: skip
    out.append(("task6 forward Euler", 6, _sub(solution(6), "            velocity[i] += acc[i] * dt\n            position[i] += velocity[i] * dt", "            position[i] += velocity[i] * dt\n            velocity[i] += acc[i] * dt")))  # fmt: skip
    out.append(("task8 axial dashpot", 8, _sub(solution(8), "- c * (v1 - v0)", "- c * (v1 - v0).dot(e) * e")))
    out.append(("task3 a = f / m written inline", 3, _sub(solution(3), "    a = f / m\n", "    a = fs * e / m\n")))
    return out


# whole runs: they fail with any mistake (the behaviour item reports a second mistake's situation as well)
WHOLE_RUN = ("item.trajectory", "item.turn.period", "item.turn.size", "item.behaviour")


def judge(mutant, result):
    """'' when the mutant failed with its own items and no other; else what went wrong."""
    failing = {t["id"] for t in result["tests"] if t["status"] != "pass"}
    own = lambda i: any(i.startswith(p) for p in mutant.own)  # noqa: E731
    if result["status"] == "pass":
        return "passed"
    if result["status"] == "error":
        return f"error: {result.get('message', '')[:200]}"
    if result.get("shrink_error"):
        return f"the shrink raised: {result['shrink_error']}"
    wrong = {i for i in failing if not own(i) and not i.startswith(WHOLE_RUN)}
    if wrong:
        return f"failed other items: {sorted(wrong)}"
    if not any(own(i) and not i.startswith(WHOLE_RUN) for i in failing):
        return f"only the trajectory failed: {sorted(failing)}"
    return ""


if __name__ == "__main__":  # the README's figures
    import argparse
    import sys
    import tempfile
    import time
    from concurrent.futures import ThreadPoolExecutor

    argparse.ArgumentParser(description="the mutation corpus's figures (docs/checker.md)").parse_args()
    sys.path.insert(0, ROOT)
    os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")
    from exercises.checker import check

    folder = tempfile.mkdtemp()

    def run(item):
        ident, task, text = item
        path = os.path.join(folder, re.sub(r"\W+", "_", ident) + ".py")
        with open(path, "w") as fh:
            fh.write(text)
        return check(task, path)

    start = time.perf_counter()
    muts = corpus()
    with ThreadPoolExecutor(2) as pool:
        results = list(pool.map(run, [(m.id, m.task, m.text) for m in muts]))
        alts = alternatives()
        alt_results = list(pool.map(run, alts))
    bad = [(m.id, judge(m, r)) for m, r in zip(muts, results, strict=True) if judge(m, r)]
    passes = sum(r["status"] == "pass" for r in results)
    for ident, why in bad:
        print(f"  {ident}: {why}")
    accepted = sum(r["status"] == "pass" for r in alt_results)
    for (ident, _, _), r in zip(alts, alt_results, strict=True):
        if r["status"] != "pass":
            print(f"  alternative {ident}: {r['status']} {r.get('message', '')[:200]}")
    print(
        f"mutants {len(muts)}, false passes {passes}, specific diagnoses {len(muts) - len(bad)}, "
        f"correct alternatives accepted {accepted}/{len(alts)}, {time.perf_counter() - start:.0f} s"
    )
