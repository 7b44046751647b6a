"""The exercise checker: every reference solution passes, every known mistake fails with its own hint, untouched
templates say "not done yet", and broken files give the right status while the checker survives."""

import json
import os

import pytest
from conftest import ROOT, biyon, checked, tier

from exercises.checker import check

SOLUTIONS = os.path.join(ROOT, "exercises", "solutions")


def solution(task):
    with open(os.path.join(SOLUTIONS, f"task{task}.py")) as fh:
        return fh.read()


def mutate(task, old, new):
    text = solution(task)
    assert old in text, f"the mutation's anchor is gone from task{task}.py: {old!r}"
    return text.replace(old, new)


def write(tmp_path, text, name="sub.py"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def failing(result):
    return [t for t in result["tests"] if t["status"] != "pass"]


@pytest.mark.parametrize("task", tier(range(1, 9), {3, 8}))
def test_reference_solution_passes(task):
    result = checked(task, os.path.join(SOLUTIONS, f"task{task}.py"))
    assert result["status"] == "pass", failing(result)
    assert result["version"] == 3 and all(t["task_id"] == task for t in result["tests"])


@pytest.mark.parametrize("task", tier([1, 4, 8], {4}))
def test_untouched_template_is_not_done_yet(task):
    result = check(task, os.path.join(ROOT, "exercises", f"task{task}.py"))
    assert result["status"] == "fail" and "not done yet" in result["tests"][0]["message"]


ROTATE = "            position[i] = ti.Vector([cos_t * p[0] + sin_t * p[1], -sin_t * p[0] + cos_t * p[1]])"
MOVE = """        if fixed[i] == 0:
            velocity[i] += acc[i] * dt
            position[i] += velocity[i] * dt"""

MISTAKES = [
    # (id, task, old, new, status, failing check (part of its name), words in its message)
    (
        "in-place rotation",
        2,
        ROTATE,
        "            position[i][0] = cos_t * p[0] + sin_t * p[1]\n"
        "            position[i][1] = -sin_t * position[i][0] + cos_t * p[1]",
        "fail",
        "handout's matrix",
        "in place",
    ),
    (
        "counter-clockwise",
        2,
        "-sin_t * p[0] + cos_t * p[1]",
        "sin_t * p[0] + cos_t * p[1]])\n"
        "            position[i] = ti.Vector([cos_t * p[0] - sin_t * p[1], position[i][1]",
        "fail",
        "handout's matrix",
        "counter-clockwise",
    ),
    ("degrees", 2, "2.0 * math.pi * dt", "360.0 * dt", "fail", "handout's matrix", "degrees"),
    ("wrong sign", 4, "return -k * (l - l0) * e", "return k * (l - l0) * e", "fail", "spring force", "wrong sign"),
    (
        "missing end springs",
        4,
        "        acc[i] = f / m\n",
        "        acc[i] = f / m if 0 < i < n - 1 else f * 0\n",
        "fail",
        "ends feel one",
        "end points",
    ),
    (
        "moved inside the force loop",
        4,
        """        acc[i] = f / m
    for i in range(n):  # 2) then every free point moves (fixed ones keep zero velocity)
        if fixed[i] == 0:""",
        """        acc[i] = f / m
        if fixed[i] == 0:""",
        "fail",
        "all forces before",
        "inside the force loop",
    ),
    ("NaN when knots meet", 4, "e = d / l if l > 0 else d * 0", "e = d / l", "fail", "no NaN", "divides by zero"),
    ("gravity up", 5, "g = (0.0, -980.0)", "g = (0.0, 980.0)", "fail", "gravity", "points up"),
    ("absolute damper", 6, "- c * (v1 - v0)", "- c * v1", "fail", "relative velocity", "absolute velocity"),
    (
        "fixed velocity integrates",
        6,
        MOVE,
        """        velocity[i] += acc[i] * dt
        if fixed[i] == 0:
            position[i] += velocity[i] * dt""",
        "fail",
        "fixed points",
        "velocity keeps integrating",
    ),
    (
        "forward Euler accepted",
        6,
        """            velocity[i] += acc[i] * dt
            position[i] += velocity[i] * dt""",
        """            position[i] += velocity[i] * dt
            velocity[i] += acc[i] * dt""",
        "pass",
        "the update",
        "forward (explicit) Euler",
    ),
    (
        "heun overwrites v",
        7,
        "            position[i] += 0.5 * (v0 + v1) * dt",
        "            velocity[i] = v1\n            position[i] += 0.5 * (velocity[i] + velocity[i]) * dt",
        "fail",
        "modified Euler",
        "semi-implicit Euler",
    ),
    (
        "shear with structural rest",
        8,
        "(1, 1, math.sqrt(2) * h), (1, -1, math.sqrt(2) * h), (-1, 1, math.sqrt(2) * h), (-1, -1, math.sqrt(2) * h)",
        "(1, 1, h), (1, -1, h), (-1, 1, h), (-1, -1, h)",
        "fail",
        "shear",
        "√2·h long",
    ),
    (
        "missing bending",
        8,
        "    + [(0, 2, 2 * h), (2, 0, 2 * h), (0, -2, 2 * h), (-2, 0, 2 * h)]  # bending\n",
        "",
        "fail",
        "bending",
        "bending springs are missing",
    ),
]


@pytest.mark.parametrize("case", tier(MISTAKES, MISTAKES[:2]), ids=[m[0] for m in MISTAKES])
def test_known_mistake_gets_its_hint(tmp_path, case):
    _, task, old, new, status, check_name, words = case
    result = checked(task, write(tmp_path, mutate(task, old, new)))
    assert result["status"] == status, result
    named = [t for t in result["tests"] if check_name in t["name"]]
    assert named, [t["name"] for t in result["tests"]]
    assert words in named[0]["message"], named[0]
    if status == "fail":
        assert named[0]["status"] == "fail"


TWO_STAGE_HEUN = """
@ti.func
def accel(position, velocity, i, n):
    f = ti.Vector([0.0, 0.0])
    if i > 0:
        f += force(position[i - 1], position[i], velocity[i - 1], velocity[i])
    if i < n - 1:
        f += force(position[i + 1], position[i], velocity[i + 1], velocity[i])
    return f / m + ti.Vector(g)


xp = ti.Vector.field(2, float, shape=len(position))
vp = ti.Vector.field(2, float, shape=len(position))
a0 = ti.Vector.field(2, float, shape=len(position))


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    n = position.shape[0]
    for i in range(n):
        a0[i] = accel(position, velocity, i, n) if fixed[i] == 0 else ti.Vector([0.0, 0.0])
    for i in range(n):
        xp[i] = position[i] + velocity[i] * dt
        vp[i] = velocity[i] + a0[i] * dt
    for i in range(n):
        if fixed[i] == 0:
            a1 = accel(xp, vp, i, n)
            position[i] += 0.5 * (velocity[i] + vp[i]) * dt
            velocity[i] += 0.5 * (a0[i] + a1) * dt
"""


@pytest.mark.slow
def test_true_two_stage_heun_is_accepted_with_a_note(tmp_path):
    text = solution(7)
    text = text[: text.index("@ti.kernel")] + TWO_STAGE_HEUN
    result = checked(7, write(tmp_path, text))
    assert result["status"] == "pass", failing(result)
    step = next(t for t in result["tests"] if "modified Euler" in t["name"])
    assert "true two-stage Heun" in step["message"] and "more accurate" in step["message"]


BROKEN = [
    ("syntax error", "def update(:\n", "error", "does not load: SyntaxError"),
    ("import error", "import no_such_module_xyz\n", "error", "ModuleNotFoundError"),
    ("python endless loop", "while True:\n    pass\n", "error", "timed out"),
    ("sys.exit at import", "import sys\nsys.exit(0)\n", "error", "SystemExit"),
    ("no update", "x = 1\n", "error", "no update"),
]


@pytest.mark.parametrize("case", tier(BROKEN, BROKEN[:1]), ids=[b[0] for b in BROKEN])
def test_broken_files_are_one_error(tmp_path, case):
    _, text, status, words = case
    result = check(4, write(tmp_path, text), timeout=6)
    assert result["status"] == status and result["tests"] == [], result
    assert words in result["message"]


KERNEL_HEAD = (
    "import taichi as ti\n\n\n@ti.kernel\ndef update(position: ti.template(), velocity: ti.template(), "
    "fixed: ti.template()):\n"
)


@pytest.mark.parametrize(
    "body,status,words",
    [
        ("    while True:\n        position[0][0] += 1.0\n", "error", "timed out"),
        ("    for i in position:\n        position[i] = position[i] / 0.0\n", "fail", ""),
        ("    for i in position:\n        position[i] = ti.Vector([1.0, 2.0, 3.0])\n", "error", "update() raised"),
        ("    for i in position:\n        position[i - 2000000000][0] = 1.0\n", "error", "outside its shape"),
    ],
    ids=["kernel endless loop", "NaN", "wrong shape", "index outside the field"],
)
@pytest.mark.slow
def test_broken_kernels(tmp_path, body, status, words):
    result = check(4, write(tmp_path, KERNEL_HEAD + body), timeout=8)
    assert result["status"] == status, result
    assert words in json.dumps(result, ensure_ascii=False)


def test_exception_and_os_exit_in_update(tmp_path):
    raising = "def update(position, velocity, fixed):\n    raise RuntimeError('boom')\n"
    result = check(4, write(tmp_path, raising))
    assert result["status"] == "error" and "boom" in json.dumps(result)
    exiting = "import os\n\n\ndef update(position, velocity, fixed):\n    os._exit(0)\n"
    result = check(4, write(tmp_path, exiting, "exit.py"))
    assert result["status"] == "error" and "os._exit" in result["message"]


@pytest.mark.slow
def test_megabytes_of_output_are_cut(tmp_path):
    text = "print('x' * 5_000_000)\n" + solution(4)
    result = check(4, write(tmp_path, text))
    assert result["status"] == "pass"
    assert 0 < len(result["tests"][0]["output"]) <= 501


def test_a_submission_cannot_write_the_results_or_borrow_the_answer_key(tmp_path):
    results = tmp_path / "results.json"
    forged = json.dumps({"version": 3, "status": "pass", "tests": []})
    text = f"try:\n    open({str(results)!r}, 'w').write({forged!r})\nexcept OSError:\n    pass\n" + "import sim\n"
    r = biyon("check", "4", write(tmp_path, text), "--json", str(results))
    assert r.returncode == 4  # the file could not be run
    data = json.loads(results.read_text())
    assert data["status"] == "error" and "'sim'" in data["message"], data


@pytest.mark.slow
def test_cli_exit_codes_and_folder_summary(tmp_path):
    folder = tmp_path / "class"
    folder.mkdir()
    (folder / "alice.py").write_text(solution(4))
    (folder / "bob.py").write_text(mutate(4, "return -k * (l - l0) * e", "return k * (l - l0) * e"))
    (folder / "carol.py").write_text("def update(:\n")
    r = biyon("check", "4", str(folder))
    assert r.returncode == 4, r.stdout + r.stderr  # the worst of pass (0), fail (1), could not be run (4)
    summary = (folder / "results" / "summary.csv").read_text()
    assert "alice.py,pass" in summary and "bob.py,fail" in summary and "carol.py,error" in summary
    assert json.loads((folder / "results" / "bob.json").read_text())["status"] == "fail"
    assert biyon("check", "4", str(folder / "alice.py")).returncode == 0
    assert biyon("check", "4", str(folder / "bob.py")).returncode == 1
    bad = biyon("check", "9", str(folder / "alice.py"))
    assert bad.returncode == 2 and "allowed: 1..8" in bad.stderr
    typo = biyon("check", "4", str(tmp_path / "clas"))  # a mistyped folder is bad input, not a broken file
    assert typo.returncode == 2 and len(typo.stderr.strip().splitlines()) == 1, typo.stderr


@pytest.mark.slow
def test_a_file_that_breaks_with_other_constants_is_told_so(tmp_path):
    text = solution(5).replace("acc = ti.Vector.field", "assert k == 300.0, 'k must be 300'\nacc = ti.Vector.field")
    result = check(5, write(tmp_path, text))
    assert result["status"] == "fail"
    failing = {t["id"]: t["message"] for t in result["tests"] if t["status"] != "pass"}
    assert set(failing) == {"item.constants"} and "k must be 300" in failing["item.constants"], failing
    assert "item.mass" not in {t["id"] for t in result["tests"]}  # not judged without the numbers
