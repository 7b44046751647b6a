"""The generated mutants (tests/generate.py), judged beside the reference solution in the app's situations and
not by the checker: an equivalent one passes the checker, any other fails it. The whole set is a study
(`python tests/generate.py`, docs/checker.md); here a seeded draw of it."""

import pytest
from generate import TASKS, judged, mutants

from exercises.checker import check

KINDS = ("->", "written as", "**2", "sqrt(", "statement deleted")


def test_the_generator_makes_every_kind_of_change_on_every_task():
    for task in TASKS:
        names = [name for name, _ in mutants(task)]
        kinds = {kind for kind in KINDS if any(kind in n for n in names)}
        want = set(KINDS) if task > 2 else {"->", "statement deleted"}  # task 2's update() reads no constant
        assert kinds == want, (task, kinds)


DRAW = [(3, 0), (6, 0), (8, 0)]  # a chain without and with a damper, and the net


@pytest.mark.slow
@pytest.mark.parametrize("task,n", DRAW, ids=[f"task{t}-{n}" for t, n in DRAW])
def test_a_generated_mutant_gets_the_verdict_its_behaviour_earns(tmp_path, task, n):
    (name, source, equivalent), *_ = judged(task, count=1, seed=100 + n)
    path = tmp_path / "mutant.py"
    path.write_text(source)
    result = check(task, str(path))
    failing = [(t["id"], t["message"]) for t in result["tests"] if t["status"] != "pass"]
    assert (result["status"] == "pass") == equivalent, (name, equivalent, result["status"], failing)
