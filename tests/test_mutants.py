"""The mutation corpus (tests/mutants.py): every mutant of the reference solutions fails, with its own items and
no other; every correct alternative passes. The suite runs a draw of it, each kind of mistake on the first and
the last task that has it (mutants.drawn); the whole corpus is a study, `python tests/mutants.py`
(docs/checker.md). A few mutants run in the fast tier."""

import os

import pytest
from conftest import checked, tier
from mutants import alternatives, corpus, drawn, judge

CORPUS = corpus()
FAST = {
    "task4 spring sign",
    "task6 absolute damper",
    "task8 gravity along z",
    "task8 shear rest h",
    "task5 f times m",
    "task6 literal k",
    "task7 heun: the half missing",
    "task3 dt missing in v",
    "task8 one direction missing (0, -1)",
    "task2 counter-clockwise",
    "task5 gravity as a force, divided by m",
}


# the fast tier's three mutants (a force, the update, a damper) and one alternative (a passing task-8 file and a
# failing one, the resized net, are in test_checker's and test_classes' fast tier already)
EVERYDAY = [m for m in CORPUS if m.id in {"task4 spring sign", "task7 heun: the half missing", "task6 absolute damper"}]
EVERYDAY_ALTERNATIVES = [a for a in alternatives() if a[0] in {"task7 velocity Verlet"}]


def _run(tmp_path, task, text):
    path = tmp_path / "sub.py"
    path.write_text(text)
    return checked(task, str(path))


@pytest.mark.parametrize("mutant", tier([m for m in CORPUS if m.id in FAST], EVERYDAY), ids=lambda m: m.id)
def test_mutant_fails_with_its_own_items(tmp_path, mutant):
    result = _run(tmp_path, mutant.task, mutant.text)
    assert judge(mutant, result) == "", [(t["id"], t["message"]) for t in result["tests"] if t["status"] != "pass"]


@pytest.mark.slow
@pytest.mark.parametrize("mutant", [m for m in drawn(CORPUS) if m.id not in FAST], ids=lambda m: m.id)
def test_every_mutant_fails_with_its_own_items(tmp_path, mutant):
    result = _run(tmp_path, mutant.task, mutant.text)
    assert judge(mutant, result) == "", [(t["id"], t["message"]) for t in result["tests"] if t["status"] != "pass"]


@pytest.mark.parametrize("alt", tier(alternatives(), EVERYDAY_ALTERNATIVES), ids=lambda a: a[0])
def test_correct_alternative_passes(tmp_path, alt):
    _, task, text = alt
    result = _run(tmp_path, task, text)
    assert result["status"] == "pass", [(t["id"], t["message"]) for t in result["tests"] if t["status"] != "pass"]


def test_corpus_covers_every_task_and_kind():
    tasks = {m.task for m in CORPUS}
    assert tasks == set(range(2, 9))
    kinds = " ".join(m.id for m in CORPUS)
    for word in (
        "×0.5",
        "×2",
        "literal",
        "sign",
        "no gravity",
        "gravity axis",
        "dt missing",
        "dt twice",
        "no normalisation",
        "f times m",
        "no shear",
        "one direction",
        "absolute damper",
    ):
        assert word in kinds, word
    assert len(CORPUS) >= 150 and os.path.exists(os.path.join(os.path.dirname(__file__), "mutants.py"))
