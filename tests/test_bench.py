"""`biyon bench`: rows in the documented shape, interleaved workers, Taichi's example loaded from the package."""

import json
import subprocess
import sys

import pytest
from conftest import ROOT, biyon

KEYS = {"impl", "scene", "n", "arch", "substeps_per_s", "knot_substeps_per_s", "compile_s", "peak_mem_mb"}


@pytest.mark.slow
def test_bench_writes_one_row_per_implementation(tmp_path):
    out = tmp_path / "bench.json"
    run = biyon("bench", "--scene", "net", "--sizes", "10", "--json", str(out))
    assert run.returncode == 0, run.stderr
    rows = json.loads(out.read_text())
    assert [r["impl"] for r in rows] == ["biyon", "numpy"]
    for r in rows:
        assert KEYS <= set(r) and "error" not in r
        assert (r["scene"], r["n"], r["arch"]) == ("net", 10, "cpu")
        assert r["substeps_per_s"] > 0 and r["knot_substeps_per_s"] == r["substeps_per_s"] * 100
        assert r["peak_mem_mb"] > 10
    assert rows[0]["ratio_to"]["numpy"] > 0  # the median of interleaved rounds' ratios
    assert "biyon" in run.stdout and "numpy" in run.stdout  # the table


def test_bad_input_gets_one_line_and_no_file(tmp_path):
    out = tmp_path / "bench.json"
    for args, what in (
        (("--sizes", "10,x", "--json", str(out)), "--sizes"),
        (("--sizes", "1", "--json", str(out)), "--sizes"),
        (("--sizes", "10", "--json", str(tmp_path / "no" / "bench.json")), "--json"),
        (("--scene", "cloth"), "--scene"),
    ):
        run = biyon("bench", *args)
        assert run.returncode == 2, args
        assert run.stderr.strip().count("\n") == 0 and what in run.stderr, run.stderr
    assert not out.exists()


@pytest.mark.slow
def test_taichi_example_worker_runs_its_substep():
    """The example is imported from the installed taichi (its ti.init redirected to the CPU) and timed."""
    code = "from app.bench import worker; worker('taichi-example', 'drape', 128, 'cpu')"
    run = subprocess.run(
        [sys.executable, "-c", code], input="run\ndone\n", cwd=ROOT, capture_output=True, text=True, timeout=300
    )
    assert run.returncode == 0, run.stderr
    answers = [json.loads(line) for line in run.stdout.splitlines() if line.startswith("{")]
    assert set(answers[0]) == {"compile_s"} and answers[1]["rate"] > 0 and answers[2]["peak_mem_mb"] > 10
