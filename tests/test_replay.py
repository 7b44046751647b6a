"""The replay page as a student meets it: `biyon render --format html` and `biyon replay FILE.npz` write one
self-contained page, opened in a real browser (Debian's Chromium driven by Playwright): play, drag to turn, the
time slider, the positions read back from the page against `biyon trace`'s arrays; and `biyon.run` from a
notebook-like script, whose arrays are trace's and whose bad settings raise the CLI's one line."""

import json
import re
import subprocess
import sys

import numpy as np
import pytest
from conftest import CHROMIUM, biyon, browser_page, shared_folder

FRAMES = 30  # half a second of task 8: enough frames to play and scrub, cheap to run
KNOT = (217, 72, 15, 255)  # the first run's colour, #d9480f, where a knot is drawn (give or take colour management)


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    """Task 8's trace and page, the drape's trace and its page by `biyon replay`, and task 3's --compare page (where
    explicit Euler diverges at t = 0.38 s)."""

    def fill(folder):
        runs = [
            ("trace", "--task", "8", "--frames", str(FRAMES), "--out", str(folder / "task8.npz")),
            ("render", "--task", "8", "--format", "html", "--frames", str(FRAMES), "--out", str(folder)),
            ("trace", "--task", "drape", "--frames", "6", "--out", str(folder / "drape.npz")),
            ("replay", str(folder / "drape.npz")),
            ("render", "--task", "3", "--format", "html", "--compare", "explicit-euler,semi-implicit-euler",
             "--frames", "30", "--out", str(folder / "compare")),
        ]  # fmt: skip
        for argv in runs:
            r = biyon(*argv, timeout=600)
            assert r.returncode == 0, (argv, r.stderr)

    return shared_folder(tmp_path_factory, "replay-pages", fill)


def data_of(path):
    page = path.read_text(encoding="utf-8")
    found = re.search(r"<script>const REPLAY=(.*?);</script>", page, flags=re.S)
    return json.loads(found.group(1).replace("<\\/", "</"))


@pytest.mark.slow  # three commands and a drape's six frames
def test_the_pages_are_self_contained_and_small(made):
    for path in (made / "task8.html", made / "drape.html", made / "compare" / "task3.html"):
        page = path.read_text(encoding="utf-8")
        assert not re.search(r"(src|href)\s*=\s*['\"]?(https?:|//)", page) and "http" not in page, path
        assert "<link" not in page and "@import" not in page
    size, run = (made / "task8.html").stat().st_size, data_of(made / "task8.html")["runs"][0]
    a_frame = (len(run["q"]) + len(run["energy"])) / run["frames"]  # base64 bytes a page frame
    assert size + a_frame * (301 - run["frames"]) < 2e6  # ten seconds of task 8 (301 page frames) within 2 MB
    drape = data_of(made / "drape.html")
    assert len(drape["runs"][0]["knots"]) == 25 * 25 and drape["sphere"] == [0.0, 0.0, 0.0, 0.3]  # thinned
    compare = data_of(made / "compare" / "task3.html")
    labels = [r["label"] for r in compare["runs"]]  # explicit Euler's run ends at its last good frame, and says so
    assert labels[0].startswith("explicit-euler (diverged at t = 0.") and labels[1] == "semi-implicit-euler"
    assert [r["frames"] for r in compare["runs"]] == [12, 16]


def _drive(page, npz, tmp_path, name):
    """Positions against the trace, play, drag to turn, the slider: the page's frame is the trace's frame."""
    x = np.load(npz)["x"]
    count, stride, knots = page.evaluate("[replay.count, replay.stride, replay.knots()]")
    assert count == len(range(0, len(x), stride))
    got = np.array(page.evaluate("[...Array(replay.count).keys()].map(f => replay.positions(f))"))
    want = x[np.arange(count) * stride][:, knots]
    precision = np.array(page.evaluate("replay.precision()"))
    assert np.all(np.abs(got - want) <= precision * (1 + 1e-9) + 1e-12), np.abs(got - want).max(axis=(0, 1))
    # play, then pause: the frame moves on by itself
    page.locator("#play").click()
    page.wait_for_function("replay.frame() > 0", timeout=10_000)
    page.locator("#play").click()
    assert page.evaluate("replay.playing()") is False
    # drag to turn: the pixels under the net change, and the knots move on the screen
    canvas = page.locator("#view0")
    before, yaw, spot = canvas.evaluate("c => c.toDataURL()"), page.evaluate("replay.yaw()"), page.evaluate(
        "replay.screen(replay.frame(), 5)")  # fmt: skip
    box = canvas.bounding_box()
    page.mouse.move(box["x"] + 150, box["y"] + 200)
    page.mouse.down()
    page.mouse.move(box["x"] + 260, box["y"] + 170, steps=6)
    page.mouse.up()
    assert canvas.evaluate("c => c.toDataURL()") != before
    assert page.evaluate("replay.yaw()") != yaw and page.evaluate("replay.screen(replay.frame(), 5)") != spot
    # the slider, moved as a user does, to frame k: the counter says k and the canvas shows the trace's frame k
    k = count - 2
    page.locator("#time").focus()
    page.keyboard.press("Home")
    for _ in range(k):
        page.keyboard.press("ArrowRight")
    assert page.evaluate("[replay.frame(), replay.drawn, +document.getElementById('time').value]") == [k, k, k]
    assert page.locator("#counter").inner_text().startswith(f"frame {k} / {count - 1}")
    fixed = set(np.flatnonzero(np.load(npz)["fixed"]))
    free = [i for i, knot in enumerate(knots) if knot not in fixed][:: max(1, len(knots) // 12)]
    for i in free:  # each knot of the trace at that time, where the view projects it, is a knot's pixel
        at = page.evaluate("p => replay.project(p)", x[k * stride][knots[i]].tolist())
        pixel = page.evaluate("([x, y]) => replay.pixel(x, y)", at)
        assert max(abs(a - b) for a, b in zip(pixel, KNOT, strict=True)) <= 6, (name, i, pixel)
    # springs coloured by stretch, on a toggle
    plain = canvas.evaluate("c => c.toDataURL()")
    page.locator("#stretch").check()
    assert canvas.evaluate("c => c.toDataURL()") != plain
    page.screenshot(path=str(tmp_path / f"{name}.png"))


@pytest.mark.slow  # a browser, and the pages' commands
@pytest.mark.skipif(CHROMIUM is None, reason="no Chromium (scripts/setup.sh installs Debian's chromium)")
def test_in_a_real_browser(made, tmp_path):
    with browser_page(1100, 750) as page:
        for html, npz in (("task8.html", "task8.npz"), ("drape.html", "drape.npz")):
            page.goto((made / html).as_uri())
            _drive(page, made / npz, tmp_path, html)
        assert page.locator("#speed option").evaluate_all("o => o.map(e => +e.value)") == [0.25, 0.5, 1, 2]
        # --compare: two views side by side that turn together (task 3 is flat: a drag leaves it)
        page.goto((made / "compare" / "task3.html").as_uri())
        assert page.locator("canvas.motion").count() == 2 and page.evaluate("replay.yaw(1)") == 0


NOTEBOOK = """
import sys
import numpy as np
import biyon

ARRAYS = ("t", "x", "v", "fixed", "energy", "substeps", "meter_frames", "omega_max", "stable_dt")
run = biyon.run(task=8, frames={frames})
trace = np.load(sys.argv[1])
assert all(np.array_equal(getattr(run, k), trace[k]) for k in ARRAYS), "arrays differ"
page = run._repr_html_()
assert page.startswith("<iframe") and "biyon-replay" in page
try:
    biyon.run(task=8, frames={frames}, k=-1)
except biyon.ConfigError as exc:
    print("message:", exc)
"""


@pytest.mark.slow  # a child that runs task 8, and the CLI's message from another
def test_the_python_api_from_a_notebook_like_script(made, tmp_path):
    script = tmp_path / "notebook.py"
    script.write_text(NOTEBOOK.format(frames=FRAMES))
    r = subprocess.run([sys.executable, str(script), str(made / "task8.npz")], cwd=tmp_path, capture_output=True,
                       text=True, timeout=300)  # fmt: skip
    assert r.returncode == 0, r.stderr
    cli = biyon("trace", "--task", "8", "--set", "k=-1", "--out", str(tmp_path / "bad.npz"))
    message = next(line for line in r.stdout.splitlines() if line.startswith("message: "))[len("message: ") :]
    assert cli.returncode == 2 and cli.stderr.strip() == f"biyon trace: error: {message}", cli.stderr
    assert not (tmp_path / "bad.npz").exists()


def test_bad_input_is_one_line_and_writes_nothing(tmp_path):
    (tmp_path / "not.npz").write_bytes(b"not a zip")
    cases = [
        (("render", "--task", "8", "--compare", "rk4,heun", "--out", str(tmp_path)),
         "--compare: only with --format html"),
        (("render", "--task", "8", "--format", "html", "--compare", "rk4,rk4", "--out", str(tmp_path)),
         "--compare: 'rk4,rk4' is not two methods A,B"),
        (("replay", str(tmp_path / "not.npz")), "is not a trace file"),
        (("replay", str(tmp_path / "none.npz")), "does not exist"),
    ]  # fmt: skip
    for argv, what in cases:
        r = biyon(*argv)
        assert r.returncode == 2 and what in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["not.npz"]


def test_the_index_links_every_page():
    """render --all --format html's index.html (docs/course-ci.yml publishes it), here from its function: a whole
    render of the eight tasks costs seconds the suite has not got."""
    from app.replay.page import index

    page = index([(task, f"task{task}.html") for task in "12345678"])
    assert re.findall(r"href='([^']+)'", page) == [f"task{t}.html" for t in "12345678"]
    assert "Task 8: Cloth" in page and "http" not in page
