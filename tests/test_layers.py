"""The import layers (docs/architecture.md) are import-linter's contracts in pyproject.toml: app above studies and
exercises, each above sim, and sim knows nothing of ours; sim's rooms in their order; no circle in any package;
and what runs in a student's sandboxed child, and the templates students copy, import no package of ours.
`lint-imports` checks them in scripts/test.sh; here it runs on the tree, and on a copy with one import that
breaks a contract. What import-linter cannot state is the last rule: those files (and the solutions, which are no
package) import the standard library, taichi and numpy only (the child blocks the rest, and a student's laptop
has only taichi and numpy to offer)."""

import ast
import os
import shutil
import subprocess
import sys

import pytest
from conftest import ROOT

OURS = ("sim", "studies", "app", "exercises", "biyon")
CHILD = ("exercises/checker/runner.py", "exercises/checker/serve.py", "sim/frontend.py")
PLAIN = {"taichi", "numpy"}
LINT = os.path.join(os.path.dirname(sys.executable), "lint-imports")


def lint(folder):
    env = dict(os.environ, PYTHONPATH=str(folder))  # the folder's packages, not the installed ones
    return subprocess.run([LINT, "--no-cache", "--no-logo"], cwd=folder, env=env, capture_output=True, text=True,
                          timeout=120)  # fmt: skip


def test_the_tree_keeps_every_contract():
    run = lint(ROOT)
    assert run.returncode == 0 and "0 broken" in run.stdout, run.stdout + run.stderr


@pytest.mark.parametrize(
    "rel, line, named",
    [
        ("sim/setup/topology.py", "import app", "sim.setup.topology -> app"),  # up across the layers
        ("sim/setup/parse.py", "from sim.facade import run", "sim.setup.parse -> sim.facade.run"),  # up sim's rooms
        ("exercises/checker/runner.py", "from . import texts", "exercises.checker.runner -> exercises.checker.texts"),
    ],
)
def test_an_import_against_a_contract_fails_the_lint_naming_it(tmp_path, rel, line, named):
    for package in OURS:
        for folder, _, names in os.walk(os.path.join(ROOT, package)):
            for name in names:
                if name.endswith(".py"):
                    src = os.path.join(folder, name)
                    dst = tmp_path / os.path.relpath(src, ROOT)
                    dst.parent.mkdir(parents=True, exist_ok=True)
                    shutil.copyfile(src, dst)
    shutil.copyfile(os.path.join(ROOT, "pyproject.toml"), tmp_path / "pyproject.toml")
    assert lint(tmp_path).returncode == 0  # the copy as it is keeps them
    with open(tmp_path / rel, "a", encoding="utf-8") as fh:
        fh.write(f"\n\ndef late():\n    {line}\n")  # a late import counts as much as one at the top
    run = lint(tmp_path)
    assert run.returncode != 0 and named in run.stdout, run.stdout


def test_what_runs_in_the_sandbox_imports_only_the_stdlib_taichi_and_numpy():
    copied = ["exercises/" + n for n in os.listdir(os.path.join(ROOT, "exercises")) if n.startswith("task")]
    solutions = os.listdir(os.path.join(ROOT, "exercises", "solutions"))
    copied += ["exercises/solutions/" + n for n in solutions if n.endswith(".py")]
    assert "exercises/task8.py" in copied and "exercises/solutions/task8.py" in copied
    wrong = []
    for rel in list(CHILD) + copied:
        with open(os.path.join(ROOT, rel), encoding="utf-8") as fh:
            tree = ast.parse(fh.read(), rel)
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level:
                wrong.append(f"{rel}:{node.lineno} imports relatively")  # the child loads these files by path
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else []
            names += [node.module] if isinstance(node, ast.ImportFrom) and node.module and not node.level else []
            for name in names:
                top = name.split(".")[0]
                if top not in set(sys.stdlib_module_names) | PLAIN:
                    wrong.append(f"{rel}:{node.lineno} imports {name}")
    assert wrong == []


def test_the_sandbox_blocks_and_hides_every_package_of_ours():
    """A package added to pyproject.toml is one the child must not import and the sandbox must not show."""
    import tomllib

    from exercises.checker import runner, sandbox

    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as fh:
        project = tomllib.load(fh)["tool"]
    packages = {p.rstrip("*") for p in project["setuptools"]["packages"]["find"]["include"]}
    assert packages == set(OURS) == set(project["importlinter"]["root_packages"])
    assert packages == set(runner.BLOCKED) == set(sandbox.OWN_PACKAGES)
