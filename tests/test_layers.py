"""The import layers (docs/architecture.md), read from the source: the runtime physics (sim/) knows nothing of the
studies, the checker or the window; the studies sit on sim/; the checker sits on sim/ and knows no window; the
files that run inside a student's sandbox, and the templates and solutions that students copy, import no biyon
package at all (the child blocks them, and a student's laptop has only taichi and numpy to offer)."""

import ast
import os

import pytest
from conftest import ROOT

OURS = ("sim", "studies", "app", "exercises")
# what each package may import of ours (itself included)
ALLOWED = {
    "sim": {"sim"},
    "studies": {"sim", "studies"},
    "exercises": {"sim", "exercises"},
    "app": {"sim", "studies", "exercises", "app"},
}
# run in the child, copied beside the student's file: stdlib, taichi and numpy only
CHILD = ("exercises/checker/runner.py", "exercises/checker/serve.py", "sim/frontend.py")
PLAIN = {"taichi", "numpy"}


def modules(package):
    for folder, _, files in os.walk(os.path.join(ROOT, package)):
        for name in sorted(files):
            if name.endswith(".py"):
                path = os.path.join(folder, name)
                yield os.path.relpath(path, ROOT).replace(os.sep, "/")


def imports(rel):
    """(module, the names taken from it, line, at module level) for each import in `rel`, relative imports
    resolved against its package."""
    with open(os.path.join(ROOT, rel), encoding="utf-8") as fh:
        tree = ast.parse(fh.read(), rel)
    package = rel.rsplit("/", 1)[0].replace("/", ".")
    top = {id(node) for node in tree.body}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, (), node.lineno, id(node) in top
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = package.split(".")
                base = ".".join(parts[: len(parts) - node.level + 1] + ([node.module] if node.module else []))
            yield base, tuple(a.name for a in node.names), node.lineno, id(node) in top


def imported(rel):
    """Top-level names of what `rel` imports, anywhere in it, with the line."""
    for module, _, line, _ in imports(rel):
        yield module.split(".")[0], line


def test_the_scanner_sees_relative_and_late_imports():
    found = {name for name, _ in imported("app/chart.py")}
    assert {"sim", "studies", "app"} <= found  # `from .args`, and the late `from studies import ...` in run()


@pytest.mark.parametrize("package", list(ALLOWED))
def test_each_package_imports_only_the_layers_below_it(package):
    wrong = [
        f"{rel}:{line} imports {name}"
        for rel in modules(package)
        for name, line in imported(rel)
        if name in OURS and name not in ALLOWED[package]
    ]
    assert wrong == []


def test_what_runs_in_the_sandbox_imports_no_biyon_package():
    files = list(CHILD) + [
        rel
        for rel in modules("exercises")
        if rel.count("/") == 1 or rel.startswith("exercises/solutions/")  # the templates and the answer key's files
    ]
    assert "exercises/task8.py" in files and "exercises/solutions/task8.py" in files
    import sys

    stdlib = set(sys.stdlib_module_names)
    wrong = [
        f"{rel}:{line} imports {name}"
        for rel in files
        for name, line in imported(rel)
        if name not in stdlib | PLAIN and not (rel in CHILD and name == "__future__")
    ]
    assert wrong == []


def test_the_sandbox_blocks_and_hides_every_package_of_ours():
    """A package added to pyproject.toml is one the child must not import and the sandbox must not show."""
    import tomllib

    from exercises.checker import runner, sandbox

    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as fh:
        packages = tomllib.load(fh)["tool"]["setuptools"]["packages"]["find"]["include"]
    top = {p.split(".")[0].rstrip("*") for p in packages}
    assert top == set(OURS) == set(runner.BLOCKED) == set(sandbox.OWN_PACKAGES)


def module_graph():
    """Module -> the modules of ours it imports at module level (a function's late import is left out: that is how
    a module reaches one above it at run time without a circle at import time)."""
    files = {}
    for package in OURS:
        for rel in modules(package):
            name = rel[: -len(".py")].replace("/", ".")
            files[name[: -len(".__init__")] if name.endswith(".__init__") else name] = rel
    graph = {}
    for name, rel in files.items():
        deps = set()
        for module, names, _, module_level in imports(rel):
            if module_level:
                deps |= {f"{module}.{n}" if f"{module}.{n}" in files else module for n in names} or {module}
        graph[name] = {d for d in deps if d in files and d != name}
    return graph


def circles_in(graph):
    """Each circle that a depth-first walk of the graph closes, as the path round it."""
    state, circles = {}, []

    def visit(node, path):
        state[node] = "open"
        for dep in sorted(graph[node]):
            if state.get(dep) == "open":
                circles.append(path[path.index(dep) :] + [dep])
            elif dep not in state:
                visit(dep, path + [dep])
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])
    return circles


def test_no_module_imports_itself_round_a_circle():
    assert circles_in({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c", "a"]]  # the walk sees one
    graph = module_graph()
    assert "sim.step.passes" in graph["sim.step.integrators"]  # relative imports resolved
    assert "sim.step.flow" in graph["sim.step.lanes"]
    assert circles_in(graph) == []
