"""What the project promises for each platform: the taichi that pip installs (from pyproject's markers, evaluated
for each platform as pip would), and the arch that auto picks on macOS."""

import os
import sys

import pytest
from conftest import ROOT

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

packaging = pytest.importorskip("packaging.requirements", reason="packaging comes with pytest")


def taichi_for(sys_platform, machine, python):
    from packaging.requirements import Requirement

    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as fh:
        deps = tomllib.load(fh)["project"]["dependencies"]
    env = {"sys_platform": sys_platform, "platform_machine": machine, "python_version": python}
    found = [Requirement(d) for d in deps if d.startswith("taichi")]
    chosen = [str(r.specifier) for r in found if r.marker is None or r.marker.evaluate(env)]
    return chosen[0] if chosen else None


@pytest.mark.parametrize(
    "platform,machine,python,want",
    [
        ("linux", "x86_64", "3.10", "==1.7.4"),
        ("linux", "x86_64", "3.13", "==1.7.4"),
        ("win32", "AMD64", "3.12", "==1.7.4"),
        ("darwin", "arm64", "3.13", "==1.7.4"),
        ("darwin", "x86_64", "3.12", "==1.7.2"),  # Intel Macs stop at 1.7.2
        ("darwin", "x86_64", "3.13", None),  # ... which has no wheel for 3.13
        ("linux", "aarch64", "3.12", None),  # no Linux Arm wheel: not promised
        ("win32", "ARM64", "3.12", None),
    ],
)
def test_pip_installs_the_taichi_that_has_a_wheel_there(platform, machine, python, want):
    assert taichi_for(platform, machine, python) == want


def test_auto_means_the_cpu_on_macos(monkeypatch):
    from sim import runtime

    monkeypatch.setattr(runtime, "cuda_present", lambda: True)
    monkeypatch.setattr(runtime.sys, "platform", "darwin")
    assert runtime.resolve_arch("auto") == "cpu"
    monkeypatch.setattr(runtime.sys, "platform", "linux")
    assert runtime.resolve_arch("auto") == "cuda"
