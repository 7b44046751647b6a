"""Issue 22's classes of mistakes, each applied to one task it fits, the first or the last by turns (mutants.ends;
BIYON_EVERY_TASK=1: to every task it fits): the file fails with its own item and cause, and no other item fails.
Plus the situations the app reaches that the old probes did not (a knot held by the mouse, a dragged point, task 1's
update(), a resized net) and the mistake that is no mistake (velocities changed in the force loop, with no damper to
feel them)."""

import os
import re

import pytest
from conftest import ROOT, checked, tier
from mutants import ends

CHAIN = (4, 5, 6, 7)


def solution(task):
    with open(os.path.join(ROOT, "exercises", "solutions", f"task{task}.py"), encoding="utf-8") as fh:
        return fh.read()


def changed(text, old, new, count=1):
    assert text.count(old) >= count, (old, text)
    return text.replace(old, new)


def held_moves(task):
    """`!= 1` for `== 0`: a knot the mouse holds (fixed = 2) moves."""
    text = solution(task)
    return re.sub(r"if fixed\[(\w+)\] == 0:", r"if fixed[\1] != 1:", text)


def memory(task):
    """The acceleration accumulated over frames: acc is never reset."""
    index = "me" if task == 8 else "i"
    return changed(solution(task), f"acc[{index}] = f / m", f"acc[{index}] += f / m")


def whole(task):
    """An integer acceleration field."""
    dim = 3 if task == 8 else 2
    return changed(solution(task), f"ti.Vector.field({dim}, float", f"ti.Vector.field({dim}, ti.i32")


def partner(task):
    """A spring from the first point to the last, which the chain does not have (task 8: a row's end wraps)."""
    text = solution(task)
    if task == 8:
        return changed(
            text,
            "if 0 <= ii < NI and 0 <= jj < NJ:\n                other = ii * NJ + jj",
            "other = ii * NJ + jj\n            if 0 <= other < NI * NJ:",
        )
    call = re.search(r"( *)f \+= force\(position\[i \+ 1\](.*)\n", text)
    extra = call.group(0).replace("i + 1", "n - 1")
    indent = call.group(1)[:-4]
    return text.replace(f"{indent}if i < n - 1:\n", f"{indent}if i == 0:\n{extra}{indent}if i < n - 1:\n", 1)


def hidden_literal(task):
    """k written as a literal while m has its handout value: the constants changed all together hide it (m is no
    longer 1 then), k changed alone shows it."""
    return changed(solution(task), "-k * (l - ", "-(k if m != 1.0 else 300.0) * (l - ")


def past_the_end(task):
    """A bound that lets the last point's neighbour index run past the chain (the net: past its last row)."""
    if task == 8:
        return changed(solution(task), "0 <= ii < NI", "0 <= ii <= NI")
    return changed(solution(task), "if i < n - 1:", "if i < n:")


def sum_for_difference(task):
    """d = p1 + p0: a force of where the knots are, not of their difference."""
    return changed(solution(task), "d = p1 - p0", "d = p1 + p0")


def root_of_2h(task):
    """One shear direction's rest length as sqrt(2 * h): √2·h at h = 1 only."""
    return changed(solution(task), "(1, 1, math.sqrt(2) * h)", "(1, 1, math.sqrt(2 * h))")


def velocity_never_changed(task):
    """The velocity update deleted: the points drift at their velocity and no force acts."""
    index = "n" if task == 8 else "i"
    return changed(solution(task), f"            velocity[{index}] += acc[{index}] * dt\n", "")


def dt_power(power):
    """v changes by a·dt^p (a / dt, a·dt**0.5): on a task with springs only, that looks like a scaled k as well."""

    def make(task):
        if task == 3:
            return changed(solution(task), "velocity[1] + a * dt", f"velocity[1] + a * dt**{power}")
        if task == 8:
            return changed(solution(task), "velocity[n] += acc[n] * dt", f"velocity[n] += acc[n] * dt**{power}")
        return changed(solution(task), "velocity[i] += acc[i] * dt", f"velocity[i] += acc[i] * dt**{power}")

    return make


def velocity_in_loop(task):
    """Each point's velocity changed right after its own force, before the next point's force."""
    early = "        acc[i] = f / m + ti.Vector(g)\n        if fixed[i] == 0:\n            velocity[i] += acc[i] * dt\n"
    text = changed(solution(task), "        acc[i] = f / m + ti.Vector(g)\n", early)
    both = "            velocity[i] += acc[i] * dt\n            position[i] += velocity[i] * dt"
    return changed(text, both, "            position[i] += velocity[i] * dt")


def moved_first(task):
    """Every point moved before any force is computed."""
    text = solution(task)
    loop = re.search(r"    for i in range\(n\):  #[^\n]*\n", text).group(0)
    text = text.replace(
        loop, "    for i in range(n):\n        if fixed[i] == 0:\n            position[i] += velocity[i] * dt\n" + loop
    )
    return changed(text, "            velocity[i] += acc[i] * dt\n            position[i] += velocity[i] * dt",
                   "            velocity[i] += acc[i] * dt")  # fmt: skip


CASES = (
    [(f"held {t}", t, held_moves, "item.fixed", "fixed.held_moved") for t in (*CHAIN, 8)]
    + [(f"memory {t}", t, memory, "item.forces", "forces.memory") for t in (*CHAIN, 8)]
    + [(f"whole {t}", t, whole, "item.forces", "forces.whole") for t in (*CHAIN, 8)]
    + [(f"partner {t}", t, partner, "item.forces", "forces.partner") for t in (*CHAIN, 8)]
    + [(f"hidden literal {t}", t, hidden_literal, "item.behaviour", "behaviour.shrunk") for t in (*CHAIN, 8)]
    + [(f"past the end {t}", t, past_the_end, "item.forces", "forces.ends") for t in CHAIN]
    + [("past the edge 8", 8, past_the_end, "item.forces", "forces.edges")]
    + [(f"p1 + p0 {t}", t, sum_for_difference, "item.forces", "forces.position") for t in (*CHAIN, 8)]
    + [("sqrt(2 * h) 8", 8, root_of_2h, "item.constants", "constants.rest_follows.shear")]
    + [(f"velocity never changed {t}", t, velocity_never_changed, "item.forces", "forces.none") for t in (4, 5, 6, 8)]
    + [(f"v by a·dt**{p} {t}", t, dt_power(p), "item.update", "update.v_dt") for t in (3, 4) for p in (-1, 0.5)]
    # dt² leaves the small-dt variant's Δv at rounding's level: the one-stage reading must allow for its noise
    + [(f"v by a·dt**2 {t}", t, dt_power(2), "item.update", "update.v_dt_twice") for t in (3, 4)]
    + [("v by a·dt**2 8", 8, dt_power(2), "item.update.net", "update.v_dt_twice")]
    + [(f"velocity in loop {t}", t, velocity_in_loop, "item.forces_first", "loop.velocity") for t in (6,)]
    + [(f"moved first {t}", t, moved_first, "item.forces_first", "loop.first") for t in (4, 5, 6)]
    + [
        ("NI for NJ", 8, lambda t: solution(t).replace("* NJ + j", "* NI + j"), "item.behaviour", "behaviour.shrunk"),
        (
            "range(100)",
            8,
            lambda t: changed(solution(t), "range(NI * NJ)", "range(100)"),
            "item.behaviour",
            "behaviour.shrunk",
        ),  # fmt: skip
        (
            "update raises",
            1,
            lambda t: changed(solution(t), "    pass  # task 1 only draws", "    position[0][0] = 1.0 / 0.0"),
            "item.star.update",
            "still.raised",
        ),  # fmt: skip
    ]
)
FAST = {"memory 5", "moved first 6", "hidden literal 7", "past the end 4"}  # chains, task 7, a spring (a net: below)


def failing(result, item=None):
    """The failing (id, cause) pairs; with `item`, the behaviour item's own leaves out where another item is
    expected (it fails with any mistake, and reports the smallest situation where the file differs)."""
    out = {(t["id"], t["cause"]) for t in result["tests"] if t["status"] != "pass"}
    if item not in (None, "item.behaviour"):
        out = {(i, c) for i, c in out if i != "item.behaviour" or c not in ("behaviour.shrunk", "behaviour.off")}
    return out


# each class on one task it fits, the first or the last by turns (mutants.ends), and the fast tier's
DRAWN = ends(CASES, lambda c: re.sub(r" \d$", "", c[0]), lambda c: c[1], keep=[c for c in CASES if c[0] in FAST])


@pytest.mark.parametrize("case", tier(DRAWN, {c for c in CASES if c[0] in FAST}), ids=lambda c: c[0])
def test_each_class_fails_with_its_own_cause_and_no_other(tmp_path, case):
    name, task, make, item, cause = case
    path = tmp_path / f"{name.replace(' ', '_')}.py"
    path.write_text(make(task))
    result = checked(task, str(path))
    got = failing(result, item)
    assert result["status"] == "fail" and got == {(item, cause)}, (result["status"], got)
    assert "shrink_error" not in result, result["shrink_error"]


def test_a_resized_net_is_named_in_the_message(tmp_path):
    path = tmp_path / "ni.py"
    path.write_text(solution(8).replace("* NJ + j", "* NI + j"))
    result = checked(8, str(path))
    line = next(t["message"] for t in result["tests"] if t["status"] == "fail")
    assert "7×12 net" in line and "should be" in line, line
    want, got = re.search(r"should be (\(.*?\)), found (\(.*?\))", line).groups()
    assert want != got  # printed to the digits that show the difference


def test_a_constant_changed_alone_is_named_in_the_message(tmp_path):
    path = tmp_path / "hidden.py"
    path.write_text(hidden_literal(5))
    line = next(t["message"] for t in checked(5, str(path))["tests"] if t["status"] == "fail")
    assert "k alone changed to 411" in line and "should be" in line, line


def test_task2_turns_a_dragged_point_from_where_it_is(tmp_path):
    """A file that turns its own copy of the first star by the total angle: a dragged point snaps back."""
    text = changed(solution(2), "@ti.kernel", "start = ti.Vector.field(2, float, shape=6)\nstart.from_numpy("
                   "__import__('numpy').array(position))\nframe = ti.field(int, shape=())\n\n\n@ti.kernel")  # fmt: skip
    text = re.sub(
        r"    for i in position:\n.*",
        "    frame[None] += 1\n    a = 2.0 * 3.141592653589793 * dt * frame[None]\n    for i in position:\n"
        "        p = start[i]\n        position[i] = ti.Vector([ti.cos(a) * p[0] + ti.sin(a) * p[1], "
        "-ti.sin(a) * p[0] + ti.cos(a) * p[1]])\n",
        text,
        flags=re.S,
    )
    path = tmp_path / "copy.py"
    path.write_text(text)
    # it also turns the pinned points (its loop has no fixed[i] == 0): the pins item says so, at the point that
    # differs most (a pinned one that moved, or a free one turned from the copy, as the draw has it)
    got = failing(checked(2, str(path)))
    assert ("item.turn.state", "turn.snaps_back") in got and len(got) == 2, got
    assert {c for i, c in got if i == "item.turn.pins"} <= {"turn.pin_moved", "turn.pin_free"}, got


def test_velocities_in_the_force_loop_without_a_damper_are_no_mistake(tmp_path):
    """Task 5 has no damper: a velocity changed early is felt by no force, so the frame is the answer key's."""
    path = tmp_path / "early.py"
    path.write_text(velocity_in_loop(5))
    result = checked(5, str(path))
    assert result["status"] == "pass", failing(result)
