"""`biyon trace`: its file, its precision, and every kind of bad input (exit 2) and divergence (exit 3)."""

import numpy as np
import pytest
from conftest import biyon, scene, tier


def test_trace_writes_every_array(tmp_path):
    out = tmp_path / "t8.npz"
    r = biyon("trace", "--task", "8", "--frames", "12", "--precision", "f64", "--meter-every", "5", "--out", str(out))
    assert r.returncode == 0, r.stderr
    d = np.load(out)
    assert d["t"].shape == (13,) and d["t"][-1] == pytest.approx(12 / 60)
    assert d["x"].shape == (13, 100, 3) and d["v"].shape == (13, 100, 3)
    assert d["fixed"].shape == (100,) and list(np.flatnonzero(d["fixed"])) == [0, 9, 90, 99]
    assert d["energy"].shape == (13,)
    assert d["substeps"].shape == (13,) and np.all(d["substeps"] == 1)
    assert list(d["meter_frames"]) == [0, 5, 10]  # the stability meter, every 5th frame
    for name in ("omega_max", "stable_dt"):
        assert d[name].shape == (3,), name
    assert np.all(d["omega_max"] > 50) and np.all(d["stable_dt"] > 1 / 60)
    ref = scene(8)  # same scene in this process (f64)
    ref.advance(12)
    np.testing.assert_allclose(d["x"][-1], ref.state()[0], atol=1e-12)
    assert d["energy"][-1] == pytest.approx(ref.energy(), rel=1e-12)
    assert r.stdout.count("{") == 0  # nothing machine-readable goes to stdout
    assert f"biyon trace: wrote {out}; plan: knots, serial (100 knots, 100 knot-substeps a frame" in r.stderr


@pytest.mark.slow
def test_f32_agrees_with_f64(tmp_path):
    out = tmp_path / "f32.npz"
    r = biyon("trace", "--task", "6", "--frames", "60", "--out", str(out))
    assert r.returncode == 0, r.stderr
    d = np.load(out)
    assert d["x"].dtype == np.float32
    ref = scene(6)
    ref.advance(60)
    scale = np.abs(ref.state()[0]).max()
    assert np.abs(d["x"][-1] - ref.state()[0]).max() < 1e-4 * scale


def test_config_file_and_set_override(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text("task = 3\npoints = [[0, 0], [0, 50]]\nk = 100\n")
    out = tmp_path / "o.npz"
    r = biyon(
        "trace", "--config", str(cfg), "--set", "k=300", "--frames", "60", "--precision", "f64", "--out", str(out)
    )
    assert r.returncode == 0, r.stderr
    y = np.load(out)["x"][:, 1, 1]
    assert y.min() == pytest.approx(9.789, abs=0.05)  # k=300 from --set, not the file's 100


def test_help_lists_settings_with_units():
    r = biyon("trace", "--help")
    assert r.returncode == 0
    for key in (
        "k ",
        "c ",
        "m ",
        "l0",
        "g ",
        "damper",
        "springs",
        "size",
        "spacing",
        "fixed",
        "points",
        "integrator",
        "dt",
        "substeps",
    ):
        assert f"  {key}" in r.stdout, key
    assert "N/unit" in r.stdout and "units/s²" in r.stdout


BAD = [
    (["--task", "9"], "--task: '9' is not a task; allowed: 1, 2"),
    (["--task", "3", "--set", "foo=1"], "unknown setting 'foo'; allowed: scene"),
    (["--task", "3", "--set", "k=abc"], "setting k: 'abc' is not a number; allowed: a number 0..1e12"),
    (["--task", "3", "--set", "k=inf"], "not a finite number; allowed: a number 0..1e12"),
    (["--task", "3", "--set", "m=0"], "setting m: '0' is out of range; allowed: a number 1e-12..1e12"),
    (["--task", "3", "--set", "k=-1"], "setting k: '-1' is out of range; allowed: a number 0..1e12"),
    (["--task", "3", "--set", "c=-2"], "setting c: '-2' is out of range"),
    (["--task", "3", "--dt", "0"], "setting dt: '0' is out of range; allowed: a number of seconds > 0, at most 3600"),
    (["--task", "3", "--dt", "-1"], "setting dt: '-1' is out of range"),
    (["--task", "3", "--frames", "-1"], "--frames: -1 must be >= 0"),
    (["--task", "3", "--frames", "x"], "--frames: invalid int value"),
    (["--task", "3", "--integrator", "leapfrog"], "invalid choice: 'leapfrog'"),
    (["--task", "3", "--set", "integrator=leapfrog"], "setting integrator: 'leapfrog' is not allowed; allowed: "),
    (["--task", "8", "--set", "size=1"], "setting size: '1,1' is out of range; allowed: N or ROWSxCOLS, 2..1024"),
    (["--task", "8", "--set", "size=5000"], "allowed: N or ROWSxCOLS, 2..1024 each"),
    (["--task", "8", "--set", "fixed=100"], "knot 100 does not exist; allowed: 0..99"),
    (["--task", "3", "--set", "g=0,1,2"], "has 3 components, and a polyline needs 2"),
    (["--task", "3", "--set", "substeps=0"], "allowed: 1..10000 or auto"),
    (["--task", "3", "--set", "noequals"], "is not key=value; allowed:"),
    (["--task", "3", "--set", "springs=diagonal"], "not a spring kind; allowed: structural, shear, bending"),
    (["--task", "3", "--config", "/no/such.toml"], "does not exist; allowed: a TOML file"),
    (["--task", "6", "--set", "k=1e308"], "setting k: '1e+308' is out of range; allowed: a number 0..1e12"),
    (["--task", "2", "--set", "turns=1e308"], "allowed: a number, |turns| <= 1e6"),
    (["--task", "6", "--set", "scene=net"], "needs a 3-component g"),
    (["--task", "6", "--set", "fixed=corners"], "'corners' is for a net; allowed:"),
]


@pytest.mark.parametrize("args,message", tier(BAD, BAD[:3], spread=True), ids=[" ".join(a) for a, _ in BAD])
def test_bad_input_one_line_exit_2_nothing_written(tmp_path, args, message):
    out = tmp_path / "bad.npz"
    import contextlib
    import io

    from app.cli import main

    err = io.StringIO()
    with contextlib.redirect_stderr(err), pytest.raises(SystemExit) as exc_info:
        code = main(["trace", *args, "--out", str(out)])
        raise SystemExit(code)
    assert exc_info.value.code == 2
    text = err.getvalue().strip()
    assert message in text and "\n" not in text, text
    assert "allowed" in text or "invalid" in text or "--frames" in text, text
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_auto_substeps_follow_the_meters_latest_estimate(tmp_path):
    """With the meter every 4th frame, substeps=auto changes only at frames where the meter ran, to the plan of
    that frame's estimate."""
    from sim.theory import stability

    out = tmp_path / "auto.npz"
    args = ("--task", "6", "--substeps", "auto", "--set", "k=30000", "--frames", "24", "--meter-every", "4")
    r = biyon("trace", *args, "--out", str(out))
    assert r.returncode == 0, r.stderr
    d = np.load(out)
    assert list(d["meter_frames"]) == list(range(0, 25, 4))
    cfg = scene(6).cfg
    for frame, stable in zip(d["meter_frames"], d["stable_dt"], strict=True):
        planned = stability.substeps_for(cfg, float(stable))
        assert d["substeps"][frame] == planned
        assert np.all(d["substeps"][frame : frame + 4] == planned)
    assert d["substeps"].max() > 1


def test_missing_folders_are_made_as_mkdir_p_does(tmp_path):
    out = tmp_path / "new" / "deeper" / "t.npz"
    r = biyon("trace", "--task", "3", "--frames", "2", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert np.load(out)["x"].shape == (3, 6, 2)
    assert sorted(p.name for p in out.parent.iterdir()) == ["t.npz"]  # no temporary file left beside it


def test_meter_every_out_of_range_is_one_line(tmp_path):
    r = biyon("trace", "--task", "3", "--meter-every", "0", "--out", str(tmp_path / "o.npz"))
    assert r.returncode == 2 and "--meter-every: 0 is out of range; allowed: 1..1000000" in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_bad_toml_is_one_line(tmp_path):
    cfg = tmp_path / "bad.toml"
    cfg.write_text("k = = 3\n")
    r = biyon("trace", "--config", str(cfg), "--out", str(tmp_path / "o.npz"))
    assert r.returncode == 2 and "not valid TOML" in r.stderr and r.stderr.strip().count("\n") == 0


@pytest.mark.parametrize(
    "args,method",
    [
        (["--task", "4", "--integrator", "explicit-euler"], "explicit-euler"),
        pytest.param(["--task", "8", "--set", "k=1e6"], "semi-implicit-euler", marks=pytest.mark.slow),
    ],
)
def test_divergence_exit_3_names_method_and_limit(tmp_path, args, method):
    out = tmp_path / "d.npz"
    r = biyon("trace", *args, "--frames", "600", "--out", str(out))
    assert r.returncode == 3, r.stderr
    line = r.stderr.strip()
    assert "\n" not in line and f"integrator {method}" in line and "dt=0.0166667" in line
    assert "h·ω_max" in line and ("limit" in line or "never stable" in line)
    assert list(tmp_path.iterdir()) == []
