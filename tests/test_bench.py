"""`biyon bench`: rows in the documented shape, interleaved workers, Taichi's example loaded from the package."""

import json
import os
import subprocess
import sys

import pytest
from conftest import ROOT, biyon

KEYS = {"impl", "scene", "n", "arch", "substeps_per_s", "knot_substeps_per_s", "compile_s", "peak_mem_mb"}


@pytest.mark.slow
def test_bench_writes_one_row_per_implementation(tmp_path):
    out = tmp_path / "bench.json"
    cache = tmp_path / "cache"
    run = biyon(
        "bench", "--scene", "net", "--sizes", "10", "--json", str(out), env=dict(os.environ, XDG_CACHE_HOME=str(cache))
    )
    assert run.returncode == 0, run.stderr
    assert not (cache / "biyon" / "machine.json").exists(), "without --record the bench changes nothing"
    rows = json.loads(out.read_text())
    assert [r["impl"] for r in rows] == ["biyon", "numpy"]
    for r in rows:
        assert KEYS <= set(r) and "error" not in r
        assert (r["scene"], r["n"], r["arch"]) == ("net", 10, "cpu")
        assert r["substeps_per_s"] > 0 and r["knot_substeps_per_s"] == r["substeps_per_s"] * 100
        assert r["peak_mem_mb"] > 10
    assert rows[0]["ratio_to"]["numpy"] > 0  # the median of interleaved rounds' ratios
    assert rows[0]["plan"].startswith("plan: lanes, serial (") and "plan" not in rows[1]  # the path biyon's took
    assert "plan: lanes, serial" in run.stderr
    assert "biyon" in run.stdout and "numpy" in run.stdout  # the table


def test_bad_input_gets_one_line_and_no_file(tmp_path):
    out = tmp_path / "bench.json"
    (tmp_path / "notes.txt").write_text("a file, not a folder\n")
    for args, what in (
        (("--sizes", "10,x", "--json", str(out)), "--sizes"),
        (("--sizes", "1", "--json", str(out)), "--sizes"),
        (("--sizes", "10", "--json", str(tmp_path / "notes.txt" / "bench.json")), "--json"),
        (("--scene", "cloth"), "--scene"),
    ):
        run = biyon("bench", *args)
        assert run.returncode == 2, args
        assert run.stderr.strip().count("\n") == 0 and what in run.stderr, run.stderr
    assert not out.exists()


@pytest.mark.slow
def test_taichi_example_worker_runs_its_substep():
    """The example is imported from the installed taichi (its ti.init redirected to the CPU, its net resized to
    48²) and timed."""
    code = "from app.bench.worker import worker; worker('taichi-example', 'drape', 48, 'cpu')"
    run = subprocess.run(
        [sys.executable, "-c", code], input="run\ndone\n", cwd=ROOT, capture_output=True, text=True, timeout=300
    )
    assert run.returncode == 0, run.stderr
    answers = [json.loads(line) for line in run.stdout.splitlines() if line.startswith("{")]
    assert set(answers[0]) == {"compile_s"} and answers[1]["rate"] > 0 and answers[2]["peak_mem_mb"] > 10


def _rows(rates):
    """Drape rows of biyon-serial and biyon-parallel: rates = {n: (serial, parallel)} substeps/s."""
    rows = []
    for n, pair in rates.items():
        for impl, rate in zip(("biyon-serial", "biyon-parallel"), pair, strict=True):
            rows.append(
                dict(
                    impl=impl,
                    scene="drape",
                    n=n,
                    arch="cpu",
                    substeps_per_s=rate,
                    knot_substeps_per_s=rate * n * n,
                    compile_s=1.0,
                    peak_mem_mb=100.0 + n / 10,
                )
            )
    return rows


def test_the_crossing_is_found_on_the_machine_and_used(tmp_path, monkeypatch):
    """Issue 14: where the serial and parallel lanes meet is measured, not hard-coded, and scenes use it."""
    from app.bench import plot
    from sim.step import machine

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert machine.serial_max_knots() == machine.DEFAULT_SERIAL_MAX_KNOTS  # nothing measured here yet
    cross = plot.crossing(_rows({32: (9, 1), 64: (8, 3), 128: (7, 6), 256: (6, 7), 512: (5, 8)}))
    assert cross["lanes_serial_max_knots"] == 128 * 256 and "128² and 256²" in cross["says"]
    # a many-core machine: parallel from 64² on (an early serial win at 32² only)
    assert plot.crossing(_rows({32: (9, 1), 64: (8, 9), 128: (7, 14)}))["lanes_serial_max_knots"] == 32 * 64
    # serial everywhere: at least the largest size measured, never lowered below what is known
    assert plot.crossing(_rows({32: (9, 1), 64: (8, 3)}))["lanes_serial_max_knots"] == 64 * 64
    assert plot.crossing(_rows({32: (9, 1)})) is None  # one size: no crossing

    machine.record(100, cross)
    assert machine.serial_max_knots() == 100
    from sim import build
    from sim.facade.scene import Scene

    cfg = build("8", settings=dict(size="16,16", substeps=32, precision="f64", arch="cpu"))  # 8192 knot-substeps
    import dataclasses

    from sim.step import plan as plans

    two = dataclasses.replace(plans.Machine.here(), threads=2)  # the suite's workers run one thread each
    assert two.lanes_serial_max_knots == 100 and two.measured
    assert (plans.plan(cfg, two).layout, plans.plan(cfg, two).schedule) == ("lanes", "flow")  # 256 knots > 100
    assert Scene(cfg).plan == plans.plan(cfg)  # and the scene takes this process's plan
    saved = json.loads(open(machine.path()).read())
    saved["key"] = "another machine"
    open(machine.path(), "w").write(json.dumps(saved))
    assert machine.serial_max_knots() == machine.DEFAULT_SERIAL_MAX_KNOTS  # a copy from elsewhere is ignored
    open(machine.path(), "w").write("{not json")
    assert machine.serial_max_knots() == machine.DEFAULT_SERIAL_MAX_KNOTS


def test_the_scaling_chart_is_a_png(tmp_path, monkeypatch):
    from app.bench import plot

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    rows = _rows({32: (9, 1), 64: (8, 3), 128: (7, 8)})
    rows.append(dict(rows[0], impl="taichi-example"))
    assert plot.plot(rows, str(tmp_path / "bench.png"))
    assert (tmp_path / "bench.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not plot.plot(rows[:2], str(tmp_path / "one.png")) and not (tmp_path / "one.png").exists()
