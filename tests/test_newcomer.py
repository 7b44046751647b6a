"""A newcomer's path, run the way a newcomer runs it: a fresh clone with no display, the README's set-up and its
quick starts parsed from the README itself (so that the two cannot drift apart), a pip-only install with no apt,
no sudo and no bubblewrap, and the CI workflows that a course copies."""

import os
import re
import shlex
import shutil
import subprocess
import sys

import pytest
from conftest import ROOT

README = os.path.join(ROOT, "README.md")


def readme():
    with open(README, encoding="utf-8") as fh:
        return fh.read()


def sections(text):
    """{heading: body} of the README's `## ` sections."""
    parts = re.split(r"^## ", text, flags=re.M)
    return {p.split("\n", 1)[0].strip(): p.split("\n", 1)[1] for p in parts[1:]}


def blocks(body, lang="bash"):
    return re.findall(rf"```{lang}\n(.*?)```", body, flags=re.S)


def commands(block):
    """(command, expected exit code) of each line of a README block: text after two spaces and # is a comment,
    and a comment that starts `exit N` says the command's exit code (else 0)."""
    out = []
    for line in block.splitlines():
        command, _, comment = line.partition("  #")
        if command.strip():
            m = re.match(r"\s*exit (\d+)", comment)
            out.append((command.strip(), int(m.group(1)) if m else 0))
    return out


def quick_starts():
    found = {h: blocks(b) for h, b in sections(readme()).items() if h.startswith("Quick start")}
    assert set(found) == {"Quick start: the teacher", "Quick start: the student", "Quick start: CI and the class"}
    return [cmd for heading in found for block in found[heading] for cmd in commands(block)]


def no_display_env(**extra):
    # a newcomer's environment: no display, no venv active, and the product's compile settings (not the suite's)
    gone = ("DISPLAY", "WAYLAND_DISPLAY", "VIRTUAL_ENV", "BIYON_FAST_COMPILE")
    env = {k: v for k, v in os.environ.items() if k not in gone}
    env.update(ENABLE_TAICHI_HEADER_PRINT="0", **extra)
    return env


def fresh_clone(tmp_path):
    """The repository as committed, cloned as a newcomer would (CI runs in such a clone already)."""
    clone = tmp_path / "biyon"
    subprocess.run(["git", "clone", "-q", ROOT, str(clone)], check=True, timeout=120)
    return clone


def test_the_readme_is_a_guide():
    text = readme()
    assert len(text.splitlines()) <= 200
    heads = list(sections(text))
    assert heads.index("Set-up") < heads.index("Quick start: the teacher") < heads.index("Commands")
    for target in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", text):
        if "://" not in target:
            assert os.path.exists(os.path.join(ROOT, target)), target
    assert "bash scripts/test.sh" in text and "python -m pip install -e ." in text
    assert re.search(r"[ぁ-んァ-ン]", sections(text)["Quick start: the student"])  # the student's part in Japanese


@pytest.mark.slow
def test_fresh_clone_with_no_display_demo_then_the_quick_starts(tmp_path):
    """`bash scripts/demo.sh` with no DISPLAY renders the demo's GIFs into out/demo/, a folder that a fresh clone
    does not have; then every quick-start command of the README, in order, gives the exit code it states."""
    clone = fresh_clone(tmp_path)
    assert not (clone / "out").exists()
    r = subprocess.run(
        ["bash", "scripts/demo.sh"], cwd=clone, env=no_display_env(), capture_output=True, text=True, timeout=900
    )
    assert r.returncode == 0, r.stderr[-3000:]
    assert "no display" in r.stderr
    assert sorted(os.listdir(clone / "out" / "demo")) == [f"task{t}.gif" for t in range(1, 9)]

    env = no_display_env(PATH=f"{clone / '.venv' / 'bin'}{os.pathsep}{os.environ['PATH']}")
    for command, code in quick_starts():
        r = subprocess.run(["bash", "-c", command], cwd=clone, env=env, capture_output=True, text=True, timeout=600)
        assert r.returncode == code, (command, r.stdout[-2000:], r.stderr[-2000:])
        assert "Traceback" not in r.stderr, (command, r.stderr[-2000:])
    media = sorted(os.listdir(clone / "out" / "media"))
    assert media == sorted(f"task{t}.{ext}" for t in range(1, 9) for ext in ("gif", "mp4"))
    summary = (clone / "out" / "class" / "results" / "summary.csv").read_text()
    assert "alice.py,pass" in summary and "bob.py,fail" in summary


@pytest.mark.slow
def test_pip_only_install_with_no_apt_sudo_or_bubblewrap(tmp_path):
    """The README's pip-only set-up in a fresh venv, with a PATH that holds Python alone: biyon installs,
    doctor tells the truth (no sandbox, no display), a student's own check runs unsandboxed with one note, and a
    class folder asks for --no-sandbox."""
    clone = fresh_clone(tmp_path)
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    os.symlink(sys._base_executable if hasattr(sys, "_base_executable") else sys.executable, bin_dir / "python3")
    env = no_display_env(PATH=str(bin_dir))
    assert all(shutil.which(t, path=env["PATH"]) is None for t in ("apt-get", "sudo", "bwrap", "bash"))

    body = sections(readme())["Set-up"]
    steps = [c for block in blocks(body, "text") for c, _ in commands(block)]
    assert steps[0].startswith("python3 -m venv .venv") and "python -m pip install -e ." in steps
    venv_bin = clone / ".venv" / "bin"
    for step in steps:
        argv = shlex.split(step)
        if argv[0] == "source":  # what activation does: the venv's bin first on PATH
            env["PATH"] = f"{venv_bin}{os.pathsep}{env['PATH']}"
            continue
        r = subprocess.run(argv, cwd=clone, env=env, capture_output=True, text=True, timeout=600)
        if argv[:2] == ["biyon", "doctor"]:
            assert r.returncode == 1, r.stdout + r.stderr  # no display here
            assert re.search(r"^-- sandbox +no bubblewrap", r.stdout, flags=re.M), r.stdout
            assert re.search(r"^ok taichi +1\.7\.4", r.stdout, flags=re.M), r.stdout
            assert re.search(r"^!! display", r.stdout, flags=re.M), r.stdout
        else:
            assert r.returncode == 0, (step, r.stderr[-3000:])

    biyon = str(venv_bin / "biyon")
    own = subprocess.run(
        [biyon, "check", "4", "exercises/solutions/task4.py", "--lang", "en"], cwd=clone, env=env,
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert own.returncode == 0, own.stdout + own.stderr
    assert own.stderr.strip().splitlines() == [
        "biyon check: note: no sandbox here (bubblewrap is missing or user namespaces are off): the file runs as "
        "a plain child process, with the timeout"
    ]
    folder = clone / "exercises" / "solutions"
    refused = subprocess.run(
        [biyon, "check", "4", str(folder), "--lang", "en"], cwd=clone, env=env, capture_output=True, text=True
    )
    assert refused.returncode == 2 and "give --no-sandbox" in refused.stderr
    assert len(refused.stderr.strip().splitlines()) == 1 and not (folder / "results").exists()


def _biyon_lines(run_text):
    return [ln.strip() for ln in run_text.splitlines() if ln.strip().startswith("biyon ")]


def _subcommand_and_flags(command):
    argv = shlex.split(command.split("  #")[0])[1:]
    return argv[0], {a.split("=")[0] for a in argv[1:] if a.startswith("--")}


def test_the_workflows_run_the_readmes_commands():
    yaml = pytest.importorskip("yaml", reason="pyyaml is in the test extras")
    from app.cli import build_parser

    with open(os.path.join(ROOT, ".github", "workflows", "ci.yml")) as fh:
        ci = yaml.safe_load(fh)
    steps = [s for job in ci["jobs"].values() for s in job["steps"]]
    assert any(s.get("run") == "bash scripts/test.sh" for s in steps)  # the README's test command, verbatim
    upload = next(s for s in steps if s.get("uses", "").startswith("actions/upload-artifact"))
    assert upload["with"]["path"].rstrip("/") == "media"
    assert all(job["runs-on"] == "ubuntu-latest" for job in ci["jobs"].values())

    with open(os.path.join(ROOT, "docs", "course-ci.yml")) as fh:
        course = yaml.safe_load(fh)
    runs = [s["run"] for job in course["jobs"].values() for s in job["steps"] if "run" in s]
    used = [line for run in runs for line in _biyon_lines(run)]
    assert {_subcommand_and_flags(c)[0] for c in used} == {"render", "check"}
    readme_commands = [c for c, _ in quick_starts() if c.startswith("biyon ")]
    parser = build_parser()
    for command in used:
        sub, flags = _subcommand_and_flags(command)
        parser.parse_args(shlex.split(command)[1:])  # a valid command line (argparse exits on a bad one)
        assert any(
            _subcommand_and_flags(c)[0] == sub and flags <= _subcommand_and_flags(c)[1] for c in readme_commands
        ), command
    assert any("scripts/setup.sh" in run for run in runs)
