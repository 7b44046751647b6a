"""Issue 36: the checker explains any mistake. Each of the six shapes that its files took, by class (a family of
mistakes applied to one task it fits, the first or the last by turns; BIYON_EVERY_TASK=1: to every one): the
smallest situation where the file differs is found in the check's own child, said in the handout's terms with the
numbers that differ, and only a cause that the file shows is named. Plus the seed: the same file gets the same
verdict and the same messages."""

import json
import os
import re
import subprocess
import sys

import pytest
from conftest import ROOT, checked, per_task, tier
from mutants import ends

from exercises.checker import check
from exercises.checker.results import seed_of

CHAIN = (4, 5, 6, 7)


def solution(task):
    with open(os.path.join(ROOT, "exercises", "solutions", f"task{task}.py"), encoding="utf-8") as fh:
        return fh.read()


def changed(text, old, new):
    assert old in text, (old, text)
    return text.replace(old, new)


def spring_law(task, new):
    """The spring's magnitude −k·(l − l0) replaced by `new` (the net's rest is the spring's own)."""
    rest = "rest" if task == 8 else "l0"
    return changed(solution(task), f"-k * (l - {rest}) * e", new.replace("REST", rest))


def stretched_only(task):
    return spring_law(task, "-k * ti.max(l - REST, 0.0) * e")


def compressed_only(task):
    return spring_law(task, "-k * ti.min(l - REST, 0.0) * e")


def speeds_damper(task):
    """The damper on |v1| − |v0| (the speeds) along e, not on the relative velocity v1 − v0."""
    return changed(solution(task), "- c * (v1 - v0)", "- c * (v1.norm() - v0.norm()) * e")


def averaged(task):
    """A middle knot's two spring forces averaged, not added."""
    return changed(solution(task), "acc[i] = f / m", "acc[i] = f / m / ti.select((i > 0) & (i < n - 1), 2.0, 1.0)")


def length_at_import(task):
    """Task 3's spring length and direction from the start, measured once at import."""
    text = changed(solution(task), "@ti.kernel", "import math\nL = math.hypot(position[1][0] - position[0][0], "
                   "position[1][1] - position[0][1])  # measured once\n\n\n@ti.kernel")  # fmt: skip
    return changed(text, "    l = d.norm()  # spring length\n", "    l = L  # spring length\n")


def one_stage_off(task):
    """Task 7's second stage weighted ¼, ¾ instead of Heun's ½, ½."""
    return changed(solution(task), "position[i] += 0.5 * (v0 + v1) * dt", "position[i] += (0.25 * v0 + 0.75 * v1) * dt")


def kept_velocity(task):
    """p moved with the average of this frame's velocity and a copy kept from the frame before."""
    text = changed(
        solution(task), "@ti.kernel", "prev = ti.Vector.field(2, float, shape=len(position))\n\n\n@ti.kernel"
    )
    kept = "            position[i] += 0.5 * (velocity[i] + prev[i]) * dt\n            prev[i] = velocity[i]"
    return changed(text, "            position[i] += velocity[i] * dt", kept)


def held_not_one(task):
    return re.sub(r"if fixed\[(\w+)\] == 0:", r"if fixed[\1] != 1:", solution(task))


def one_minus_fixed(task):
    """The update multiplied by 1 − fixed[i] in place of the if: the mouse's 2 moves the knot backwards."""
    text = changed(solution(task), "        if fixed[i] == 0:\n            velocity[i] += acc[i] * dt\n",
                   "        if True:\n            velocity[i] += acc[i] * dt * (1 - fixed[i])\n")  # fmt: skip
    return changed(text, "position[i] += velocity[i] * dt", "position[i] += velocity[i] * dt * (1 - fixed[i])")


def mirrored(task):
    return changed(solution(task), "-sin_t * p[0] + cos_t * p[1]", "sin_t * p[0] - cos_t * p[1]")


def hidden_k(task):
    """k written as a literal where the spring uses it: right as written, wrong when k alone changes."""
    rest = "rest" if task == 8 else "l0"
    return changed(solution(task), f"-k * (l - {rest})", f"-300.0 * (l - {rest})")


def failing(result):
    return {t["id"]: t for t in result["tests"] if t["status"] != "pass"}


def failing_items(tmp_path, task, text):
    """The failing items of a check of `text` as task `task`'s file (the seed follows the text, not the name)."""
    path = tmp_path / "sub.py"
    path.write_text(text)
    return failing(checked(task, str(path)))


def shrunk(result):
    assert "shrink_error" not in result, result["shrink_error"]
    said = failing(result).get("item.behaviour")
    assert said is not None and said["cause"] == "behaviour.shrunk", failing(result)
    return said["message"]


NUMBERS = re.compile(r"should be (\(.*?\)|[-\d.e]+),? found (\(.*?\)|[-\d.e]+)")


def assert_numbers_differ(result):
    """Shape 6: every "should be X, found Y" that a message shows differs at the digits it shows."""
    for t in result["tests"]:
        for want, got in NUMBERS.findall(t["message"]):
            assert want != got, t["message"]


# (class, tasks, make, what the counterexample's message must say: the knot, the partner, the axis, the condition)
LOCATED = [
    ("stretched only", (*CHAIN, 8), stretched_only, r"compressed|moves the other way"),
    ("compressed only", (4, 6), compressed_only, r"stretched from .*while the spring is compressed"),
    ("speeds damper", (6, 7, 8), speeds_damper, r"moving at .* along [+−][xyz]"),
    ("averaged", (4, 6), averaged, r"p5 moved .* along \+x .*half as much"),
    ("one stage off", (7,), one_stage_off, r"position after the frame should be"),
    ("kept velocity", (4, 5), kept_velocity, r"keeps something from one call to the next"),
]
FAST = {("stretched only", 4), ("speeds damper", 8), ("averaged", 6), ("kept velocity", 4)}
CASES = [(name, t, make, want) for name, tasks, make, want in LOCATED for t in tasks]
# each class on one task, its first or its last by turns, and the fast tier's
CASES = ends(CASES, lambda c: c[0], lambda c: c[1], keep=[c for c in CASES if c[:2] in FAST])


@pytest.mark.parametrize("case", tier(CASES, {c for c in CASES if c[:2] in FAST}), ids=lambda c: f"{c[0]} {c[1]}")
def test_the_smallest_situation_locates_the_mistake(tmp_path, case):
    """Shapes 1 and 2: a file that no term explains (it gave up) or whose update is no known method gets the
    simplest situation where it differs, and what the difference follows there."""
    name, task, make, want = case
    path = tmp_path / "f.py"
    path.write_text(make(task))
    result = checked(task, str(path))
    line = shrunk(result)
    assert re.search(want, line), line
    assert "smallest situation found" in line and "should be" in line, line
    gave_up = [t for t in failing(result).values() if t["cause"].startswith("forces.unexplained")]
    assert all(t["cause"] == "forces.unexplained.shrunk" for t in gave_up), gave_up
    assert "forces.none" not in {t["cause"] for t in failing(result).values()}  # shape 5: its velocity changes
    assert_numbers_differ(result)
    assert result["counterexample"]["knot"] >= 0 and result["counterexample"]["message"] == line


@pytest.mark.parametrize("task", per_task((4, 5, 6, 7, 8), {5}))
def test_one_constant_alone_is_named_not_all_of_them(tmp_path, task):
    """Shape 3: a literal in place of k shows with k alone changed, not with every constant changed at once."""
    path = tmp_path / "k.py"
    path.write_text(hidden_k(task))
    line = shrunk(checked(task, str(path)))
    assert "k alone changed to 411" in line and "constants changed" not in line, line


@pytest.mark.parametrize("task", per_task((4, 6), {4}))
def test_averaged_springs_are_not_called_half_of_k(tmp_path, task):
    """Shape 4: the forces of a middle knot's two springs averaged read as k = 150 there, but the ends (one
    spring) feel 300: the cause named is the sum, not k."""
    said = failing_items(tmp_path, task, averaged(task))
    assert said["item.spring.law"]["cause"] == "spring.k.by_degree", said["item.spring.law"]
    assert "half the handout" not in said["item.spring.law"]["message"]


def test_a_length_measured_once_is_not_called_a_wrong_k(tmp_path):
    """Shape 4: l fixed at import makes the force −k(L − l0)/L·d, a spring of another k *and* rest 0: both said."""
    path = tmp_path / "once.py"
    path.write_text(length_at_import(3))
    result = checked(3, str(path))
    said = failing(result)
    assert said["item.spring.law"]["cause"] == "spring.k_rest", said["item.spring.law"]
    assert "rest length 0" in said["item.spring.law"]["message"]
    assert "at rest" in shrunk(result)


def test_a_mirrored_star_is_not_called_a_turn(tmp_path):
    """Shapes 4 and 6: a mirror is orthogonal but no turn; the point shown is one that differs."""
    path = tmp_path / "mirror.py"
    path.write_text(mirrored(2))
    result = checked(2, str(path))
    assert failing(result)["item.turn.matrix"]["cause"] == "turn.mirrored", failing(result)
    assert_numbers_differ(result)


@pytest.mark.parametrize(
    "make,cause",
    [(held_not_one, "fixed.held_moved"), (one_minus_fixed, "fixed.held_moved.one_minus")],
    ids=["!= 1", "1 - fixed"],
)
def test_the_pin_hint_names_only_code_the_file_has(tmp_path, make, cause):
    """Shape 5: "1 − fixed[i] moves it backwards" is said only of a file that has 1 − fixed[i]."""
    path = tmp_path / "pin.py"
    path.write_text(make(4))
    said = failing(checked(4, str(path)))
    assert said["item.fixed"]["cause"] == cause, said["item.fixed"]


def test_task2_pins_a_point(tmp_path):
    """Task 2 probes pins too (1 and the mouse's 2): a file that turns every point fails, and says which."""
    path = tmp_path / "nopin.py"
    path.write_text(changed(solution(2), "        if fixed[i] == 0:\n", "        if True:\n"))
    said = failing(checked(2, str(path)))
    assert set(said) == {"item.turn.pins"}, said
    assert re.search(r"p\d is pinned \(fixed = [12]\)", said["item.turn.pins"]["message"])


def test_a_floor_below_the_start_fails(tmp_path):
    """Item 5: the probes reach the view's edges and the bottom of the swing, so a knot stopped at a height the
    start never reaches fails on every draw."""
    path = tmp_path / "floor.py"
    path.write_text(changed(solution(6), "            position[i] += velocity[i] * dt",
                            "            position[i] += velocity[i] * dt\n"
                            "            position[i][1] = ti.max(position[i][1], -150.0)"))  # fmt: skip
    for seed in (0, 1, 2):
        result = check(6, str(path), seed=seed)
        assert result["status"] == "fail" and "item.behaviour" in failing(result), (seed, failing(result))


def _verdict(result):
    return result["status"], [(t["id"], t["status"], t["message"]) for t in result["tests"]], result["seed"]


def test_the_same_file_gets_the_same_verdict_five_times(tmp_path):
    path = tmp_path / "same.py"
    path.write_text(stretched_only(5))
    first = _verdict(check(5, str(path)))
    assert first[2] == seed_of(str(path))
    for _ in range(4):
        assert _verdict(check(5, str(path))) == first


def test_seed_on_the_command_line(tmp_path):
    path = tmp_path / "s.py"
    path.write_text(solution(4))
    run = lambda *a: subprocess.run([sys.executable, "-m", "app", "check", "4", str(path), *a],  # noqa: E731
                                    cwd=ROOT, capture_output=True, text=True, timeout=120)  # fmt: skip
    for bad in ("-1", "x", str(2**63)):
        out = run("--seed", bad)
        lines = out.stderr.strip().splitlines()
        assert out.returncode == 2 and len(lines) == 1 and "--seed" in lines[0], (bad, out.stderr)
    out = run("--seed", "7", "--json", str(tmp_path / "r.json"))
    assert out.returncode == 0, out.stderr
    assert json.loads((tmp_path / "r.json").read_text())["seed"] == 7


def wrong_pin_index(task):
    """The pin test reads another point's fixed: p0's, which the start fixes, so nothing moves."""
    return re.sub(r"if fixed\[(\w+)\] == 0:", "if fixed[0] == 0:", solution(task))


def last_without_acc(task):
    """acc's line indented under the last neighbour's if: the last point gets no acceleration at all."""
    text = solution(task)
    line = re.search(r"\n        acc\[i\] = f / m[^\n]*", text).group(0)
    call = re.search(r"\n            f \+= force\(position\[i \+ 1\][^\n]*", text).group(0)
    return text.replace(line, "").replace(call, call + line.replace("\n        ", "\n            "))


def damper_after_mass(task):
    """The damper's force added to the acceleration after the springs' division by m."""
    text = changed(solution(task), "return -k * (l - l0) * e - c * (v1 - v0)", "return -k * (l - l0) * e")
    for side in ("i - 1", "i + 1"):
        call = f"            f += force(position[{side}], position[i], velocity[{side}], velocity[i])"
        text = changed(text, call, call + f"\n            fd -= c * (velocity[i] - velocity[{side}])")
    text = changed(
        text, "        f = ti.Vector([0.0, 0.0])\n", "        f = ti.Vector([0.0, 0.0])\n        fd = f * 0\n"
    )
    return changed(text, "acc[i] = f / m + ti.Vector(g)", "acc[i] = f / m + ti.Vector(g) + fd")


def position_dt_twice(task):
    return re.sub(r"(position\[\w+\] \+?= ?(?:position\[\w+\] \+ )?velocity\[\w+\] \* dt)", r"\1 * dt", solution(task))


@pytest.mark.parametrize("task", per_task((3, 4), {3}))
def test_a_pin_test_on_another_point_is_not_called_not_done(tmp_path, task):
    said = failing_items(tmp_path, task, wrong_pin_index(task))
    (only,) = said.values()
    assert only["cause"] == "moved_nothing" and "not done" not in only["message"], only


@pytest.mark.parametrize("task", per_task((4, 5, 6), {4}))
def test_one_end_without_a_spring_names_that_end(tmp_path, task):
    said = failing_items(tmp_path, task, last_without_acc(task))
    assert said["item.spring.segments"]["cause"] == "spring.end", said
    assert said["item.spring.segments"]["message"].startswith("p5, an end point, feels no spring")


@pytest.mark.parametrize("task", per_task((6, 7), {6}))
def test_a_damper_not_divided_by_m_is_not_called_the_springs(tmp_path, task):
    said = failing_items(tmp_path, task, damper_after_mass(task))
    assert said["item.mass"]["cause"] == "mass.unused.damper", said["item.mass"]


@pytest.mark.parametrize("task", per_task((3, 4), {3}))
def test_a_file_that_follows_no_method_is_shown_the_handouts_answer(tmp_path, task):
    """p += v·dt·dt: at the handout's dt the shrink compares with the handout's own method, whose position moves
    in a frame from rest (forward Euler's would not, and "should not change" would be false)."""
    path = tmp_path / "dt2.py"
    path.write_text(position_dt_twice(task))
    line = shrunk(checked(task, str(path)))
    assert "should not" not in line and "0.0167 times as much" in line, line


def rest_on_first_call(task):
    """Each segment's rest length measured from the state of the first call (right when the window starts the
    task, wrong when it loads the file in the middle of a run)."""
    text = changed(solution(task), "@ti.func", "rest = ti.field(float, shape=len(position))\n"
                   "measured = ti.field(int, shape=())\n\n\n@ti.func")  # fmt: skip
    first = "    if measured[None] == 0:\n        for i in range(n - 1):\n"
    first += "            rest[i] = (position[i + 1] - position[i]).norm()\n        measured[None] = 1\n"
    text = changed(text, "    n = position.shape[0]\n", "    n = position.shape[0]\n" + first)
    text = changed(changed(text, "def force(p0, p1", "def force(r, p0, p1"), "(l - l0)", "(l - r)")
    text = changed(text, "force(position[i - 1]", "force(rest[i - 1], position[i - 1]")
    return changed(text, "force(position[i + 1]", "force(rest[i], position[i + 1]")


@pytest.mark.parametrize("task", per_task((4, 5, 6, 7), {6}))
def test_a_rest_length_measured_on_the_first_call_is_named(tmp_path, task):
    """Item 5: a file loaded in the middle of a run. Its first call is from a moved state, so the rest length it
    measures there is wrong; the shrink finds that the file takes the first state for the rest state."""
    path = tmp_path / "first.py"
    path.write_text(rest_on_first_call(task))
    line = shrunk(checked(task, str(path)))
    assert "first called with as the rest state" in line, line


def velocity_not_stored(task):
    """Task 3: the new velocity computed into a local and used for p, never written back."""
    text = changed(solution(task), "velocity[1] = velocity[1] + a * dt  # v = v1 + a·dt",
                   "v = velocity[1] + a * dt  # v = v1 + a·dt")  # fmt: skip
    return changed(text, "position[1] = position[1] + velocity[1] * dt", "position[1] = position[1] + v * dt")


@pytest.mark.parametrize(
    "make,task",
    [(velocity_not_stored, 3), (wrong_pin_index, 3), (wrong_pin_index, 4)],
    ids=["v not stored 3", "pin index 3", "pin index 4"],
)
def test_the_first_call_is_named_only_where_the_file_shows_it(tmp_path, make, task):
    """Shape 4: "its rest lengths come from the first call" is said only of a file that does what the answer key
    does with those rest lengths, not of every file whose forces vanish somewhere."""
    path = tmp_path / "f.py"
    path.write_text(make(task))
    result = checked(task, str(path))
    assert all("first called with" not in t["message"] for t in result["tests"]), failing(result)


def scaled_by_dt(task, term, how):
    """One term of the acceleration multiplied (how = "* dt") or divided ("/ dt") by dt."""
    acc = "acc[me]" if task == 8 else "acc[i]"
    if term == "gravity":
        return changed(solution(task), f"{acc} = f / m + ti.Vector(g)", f"{acc} = f / m + ti.Vector(g) {how}")
    if term == "damper":
        return changed(solution(task), "- c * (v1 - v0)", f"- c * (v1 - v0) {how}")
    return changed(solution(task), f"{acc} = f / m + ti.Vector(g)", f"{acc} = f {how} / m + ti.Vector(g)")


SCALED = [(5, "gravity", "* dt"), (8, "gravity", "* dt"), (6, "gravity", "/ dt"), (6, "damper", "* dt"),
          (7, "damper", "* dt"), (8, "damper", "* dt"), (5, "spring", "* dt")]  # fmt: skip
SCALED_FAST = {(6, "damper", "* dt")}
SCALED = ends(SCALED, lambda c: c[1:], lambda c: c[0], keep=SCALED_FAST)


@pytest.mark.parametrize("case", tier(SCALED, SCALED_FAST, spread=False), ids=lambda c: " ".join(map(str, c)))
def test_a_term_scaled_by_dt_is_named_with_its_power(tmp_path, case):
    """At the measuring dt a term times dt is a millionth of itself and read as missing; measured at a second dt
    it grows tenfold, and its own item says so. The update and the other terms pass: with the term as it is at
    the written dt, the frame is the handout's update."""
    task, term, how = case
    said = failing_items(tmp_path, task, scaled_by_dt(task, term, how))
    item = {"gravity": "item.gravity", "damper": "item.damper"}.get(term, "item.spring.structural" if task == 8
                                                                     else "item.spring.law")  # fmt: skip
    word = {"* dt": "multiplied by dt", "/ dt": "divided by dt"}[how]
    assert said[item]["cause"] == "scaled" and word in said[item]["message"], said
    assert set(said) - {item, "item.behaviour"} <= ({"item.spring.shear", "item.spring.bending"} if term == "spring"
                                                   else set()), said  # fmt: skip


def test_a_term_off_by_a_factor_is_not_read_as_scaled(tmp_path):
    """The control: gravity twice as large is measured at the second dt too, and stays 'twice'."""
    path = tmp_path / "twice.py"
    path.write_text(changed(solution(5), "acc[i] = f / m + ti.Vector(g)", "acc[i] = f / m + 2 * ti.Vector(g)"))
    said = failing(checked(5, str(path)))
    assert said["item.gravity"]["cause"] == "gravity.size.twice", said


def six_points_only(task):
    """The loops written for the handout's six points (range(6), i < 5), not for position.shape[0]."""
    text = solution(task).replace("for i in range(n):", "for i in range(6):")
    return changed(text, "if i < n - 1:", "if i < 5:")


@pytest.mark.parametrize("task", per_task((4, 5, 6, 7), {4}))
def test_a_loop_written_for_six_points_fails_on_a_longer_chain(tmp_path, task):
    """Other sizes: the window runs the file's own `position`, so a chain of another length is a situation the
    app reaches. The check runs a chain of nine points last, and the smallest situation is said there."""
    path = tmp_path / "six.py"
    path.write_text(six_points_only(task))
    result = checked(task, str(path))
    assert set(failing(result)) == {"item.behaviour"}, failing(result)
    assert "a chain of 9 points" in shrunk(result)


def velocity_replaced(task):
    """v = a·dt in place of v = v + a·dt: the old velocity is dropped every frame."""
    if task == 3:
        return changed(solution(task), "velocity[1] = velocity[1] + a * dt", "velocity[1] = a * dt")
    i = "n" if task == 8 else "i"
    return changed(solution(task), f"velocity[{i}] += acc[{i}] * dt", f"velocity[{i}] = acc[{i}] * dt")


@pytest.mark.parametrize("task", per_task((3, 4, 5, 6, 8), {4}))
def test_a_velocity_replaced_is_not_called_a_damper(tmp_path, task):
    """Δv/dt = a − v/dt reads as a damper on the knot's own velocity of exactly 1/dt: the update item names it,
    and no damper item fails."""
    said = failing_items(tmp_path, task, velocity_replaced(task))
    update = "item.update.net" if task == 8 else "item.update"
    assert said[update]["cause"] == "update.v_forgotten" and set(said) == {update, "item.behaviour"}, said


def position_literal(task):
    """The position step moves by v / 60.0, a literal where dt belongs; the velocity step uses dt."""
    if task == 3:
        return changed(solution(task), "position[1] + velocity[1] * dt", "position[1] + velocity[1] / 60.0")
    if task == 7:
        return changed(solution(task), "0.5 * (v0 + v1) * dt", "0.5 * (v0 + v1) / 60.0")
    i = "n" if task == 8 else "i"
    return changed(solution(task), f"position[{i}] += velocity[{i}] * dt", f"position[{i}] += velocity[{i}] / 60.0")


@pytest.mark.parametrize("task", per_task((3, 4, 5, 6, 7, 8), {5}))
def test_a_literal_in_the_position_step_alone_is_named_alone(tmp_path, task):
    """The positions move by the written dt while the velocity follows the checker's: the constants item names
    the literal, and neither the forces nor the update's dt are blamed."""
    said = failing_items(tmp_path, task, position_literal(task))
    assert said["item.constants"]["cause"] == "constants.literal" and "1/60" in said["item.constants"]["message"]
    assert set(said) == {"item.constants", "item.behaviour"}, said


def velocity_from_a_copy(task):
    """The velocity step starts from a copy of v that the file keeps from its previous call, not from v itself
    (the same when the app runs frame after frame from the start; another frame after a reload or a drag)."""
    field = "vold = ti.Vector.field(2, float, shape=len(position))\n\n\n@ti.kernel"
    text = changed(solution(task), "@ti.kernel", field)
    return changed(text, "            velocity[i] += acc[i] * dt\n",
                   "            velocity[i] = vold[i] + acc[i] * dt\n            vold[i] = velocity[i]\n")  # fmt: skip


@pytest.mark.parametrize("task", per_task((4, 5, 6), {5}))
def test_a_velocity_kept_by_the_file_is_not_blamed_on_acc(tmp_path, task):
    """The memory is in the file's own copy of v, not in acc: the message names both places, neither alone."""
    said = failing_items(tmp_path, task, velocity_from_a_copy(task))
    assert said["item.forces"]["cause"] == "forces.memory", said
    assert "a velocity or position kept" in said["item.forces"]["message"], said["item.forces"]


def damper_inside_the_guard(task):
    """The `if l > 0` that keeps e = d/l finite wraps the damper too: two knots on top of each other lose it."""
    guarded = ("    f = ti.Vector([0.0, 0.0])\n    if l > 0:\n        f = -k * (l - l0) * d / l - c * (v1 - v0)\n"
               "    return f\n")  # fmt: skip
    return changed(solution(task), "    e = d / l if l > 0 else d * 0\n    return -k * (l - l0) * e - c * (v1 - v0)\n",
                   guarded)  # fmt: skip


def spring_pushes_along_x_at_l0(task):
    """At l = 0 the spring takes the direction (1, 0): a choice where the direction is undefined, not a mistake."""
    return changed(solution(task), "e = d / l if l > 0 else d * 0", "e = d / l if l > 0 else ti.Vector([1.0, 0.0])")


@pytest.mark.parametrize("task", per_task((6, 7), {6}))
def test_the_damper_acts_when_two_knots_meet(tmp_path, task):
    """At l = 0 only the spring's direction is undefined: a damper dropped there fails the meeting item, and a
    spring given some direction there does not."""
    said = failing_items(tmp_path, task, damper_inside_the_guard(task))
    assert said["item.meet"]["cause"] == "meet.damper" and "p2 on p1" in said["item.meet"]["message"], said
    path = tmp_path / "right.py"
    path.write_text(spring_pushes_along_x_at_l0(task))
    assert checked(task, str(path))["status"] == "pass"
