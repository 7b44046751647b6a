"""The class report as a teacher meets it: `biyon check 8 DIR --html` on a class with passing, failing, erroring
and copied files, read by parsing the page and in a real browser (Debian's Chromium driven by Playwright, no
browser download); grades.csv; the one-file report; bad --weights."""

import csv
import json
import os
import re

import pytest
from conftest import CHROMIUM, ROOT, biyon, browser_page, folder_flags, shared_folder, tier

SOLUTION = os.path.join(ROOT, "exercises", "solutions", "task8.py")
TEMPLATE = os.path.join(ROOT, "exercises", "task8.py")


def read(path):
    with open(path, encoding="utf-8") as fh:
        return fh.read()


@pytest.fixture(scope="module")
def klass(tmp_path_factory):
    """Five files: a correct one, a copy of it (comments gone, names changed), one with g off by ten, the
    untouched template, and one that does not import."""

    def fill(folder):
        solution = read(SOLUTION)
        (folder / "alice.py").write_text(solution)
        copy = re.sub(r"#[^\n]*", "", solution).replace("acc", "accel_total")
        (folder / "carol.py").write_text(copy)
        (folder / "dave.py").write_text(solution.replace("9.8", "0.98"))
        (folder / "bob.py").write_text(read(TEMPLATE))
        (folder / "erin.py").write_text("import numpy_that_is_not_there\n")
        r = biyon("check", "8", str(folder), "--html", "--lang", "en", *folder_flags(), timeout=600)
        assert r.returncode == 4, r.stdout + r.stderr  # a file that could not be run is the worst status

    return shared_folder(tmp_path_factory, "report-class", fill)


def data_of(page):
    return json.loads(re.search(r"<script>const DATA=(.*?);</script>", page, flags=re.S).group(1).replace("<\\/", "</"))


@pytest.mark.slow  # the class's five checks
def test_a_class_check_names_files_inside_the_class_folder(klass):
    """No page, JSON or CSV of a class check holds a path of the teacher's machine: erin.py's "does not load"
    names erin.py."""
    for name in sorted(os.listdir(klass / "results")):
        text = read(klass / "results" / name)
        assert str(klass) not in text and str(klass.parent) not in text, name
    assert json.loads(read(klass / "results" / "erin.json"))["message"].startswith("erin.py does not load")


@pytest.mark.slow  # the class's five checks; the everyday tier keeps the one-file page
def test_the_page_is_self_contained_and_counts_the_class(klass):
    page = read(klass / "results" / "report.html")
    assert not re.search(r"(src|href)\s*=\s*['\"]?(https?:|//)", page) and "http://" not in page
    assert "https://" not in page and "<link" not in page and "@import" not in page
    for status, n in (("pass", 2), ("fail", 2), ("error", 1)):
        assert re.search(rf"id=count-{status} data-count={n}>", page), status
    data = data_of(page)
    assert [s["file"] for s in data["students"]] == ["alice.py", "bob.py", "carol.py", "dave.py", "erin.py"]
    bars = dict(re.findall(r"data-item='([^']+)' data-share=(\d+)", page))
    assert bars["item.gravity"] == "40"  # alice and carol of five; dave's g and the template fail; erin errors
    assert os.path.getsize(klass / "results" / "report.html") < 600_000


@pytest.mark.slow  # the class's five checks; the everyday tier keeps the one-file page
def test_common_mistakes_are_grouped_by_cause(klass):
    page = read(klass / "results" / "report.html")
    groups = re.findall(r"<div class=group data-n=(\d+)><b>([^<]+)</b>: ([^<]*)<", page)
    gravity = [g for g in groups if g[1].startswith("gravity")]
    assert len(gravity) == 1 and gravity[0][0] == "1" and "(0, -0.98, 0)" in gravity[0][2]
    assert any("not done yet" in g[2] for g in groups)


@pytest.mark.slow  # the class's five checks; the everyday tier keeps the one-file page
def test_similar_pairs_find_the_copy_and_not_the_template(klass):
    data = data_of(read(klass / "results" / "report.html"))
    pairs = {(p["a"], p["b"]): p["score"] for p in data["pairs"]}
    assert pairs.get(("alice.py", "carol.py"), 0) >= 0.9, pairs
    assert not any("bob.py" in pair or "erin.py" in pair for pair in pairs)


@pytest.mark.slow  # the class's five checks; the everyday tier keeps the one-file page
def test_grades_csv_for_the_lms(klass):
    with open(klass / "results" / "grades.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == ["student_id", "score", "max_score", "status"]
    got = {r["student_id"]: (float(r["score"]), float(r["max_score"]), r["status"]) for r in rows}
    top = got["alice"][1]
    assert top >= 10 and got["alice"] == (top, top, "pass") and got["carol"] == (top, top, "pass")
    assert got["erin"] == (0.0, top, "error") and got["bob"][0] == 0.0 and 0 < got["dave"][0] < top


@pytest.mark.parametrize("task", tier([6, 8], {6}))  # the everyday tier: a chain's page (a net's: the suite)
def test_one_file_gets_its_own_page(tmp_path, task):
    path = tmp_path / "mine.py"
    path.write_text(read(os.path.join(ROOT, "exercises", "solutions", f"task{task}.py")))
    r = biyon("check", str(task), str(path), "--html", "--lang", "ja")
    assert r.returncode == 0, r.stderr
    page = read(tmp_path / "mine.report.html")
    data = data_of(page)
    assert data["lang"] == "ja" and [s["file"] for s in data["students"]] == ["mine.py"]
    assert data["students"][0]["motion"]["dim"] == (3 if task == 8 else 2) and len(data["reference"]) > 1
    assert "模範解答と並べた動き" in page


def test_a_failing_file_shows_its_counterexample(tmp_path):
    """The shrunk counterexample drawn beside its message: the knots, the knot that differs ringed, and the answer
    key's and the file's acceleration there as arrows of two colours (app/report/counterexample.py)."""
    path = tmp_path / "mine.py"
    solution = read(os.path.join(ROOT, "exercises", "solutions", "task4.py"))
    path.write_text(solution.replace("-k * (l - l0) * e", "-k * ti.max(l - l0, 0.0) * e"))  # pulls, never pushes
    r = biyon("check", "4", str(path), "--html", "--lang", "en")
    assert r.returncode == 1, r.stderr
    page = read(tmp_path / "mine.report.html")
    student = data_of(page)["students"][0]
    svg = student["counter"]
    assert svg.startswith("<svg") and svg.count("class=ring") == 1, svg[:200]
    assert "class=arrow-key" in svg and "class=arrow-file" not in svg  # the file's force is zero there
    group = re.search(r"<div class=group[^>]*>(<svg.*?</svg>)<b>[^<]*</b>: the smallest situation found", page)
    assert group is not None and group.group(1) == svg  # beside the message that it draws


def test_bad_weights_are_one_line(tmp_path):
    path = tmp_path / "mine.py"
    path.write_text(read(SOLUTION))
    for weights, what in (("item.gravity=x", "is not ITEM=WEIGHT"), ("item.nothing=2", "is not a checker item")):
        r = biyon("check", "8", str(tmp_path), "--weights", weights, *folder_flags())
        assert r.returncode == 2 and what in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert not (tmp_path / "results").exists()


@pytest.mark.slow
@pytest.mark.skipif(CHROMIUM is None, reason="no Chromium (scripts/setup.sh installs Debian's chromium)")
def test_in_a_real_browser(klass, tmp_path):
    url = (klass / "results" / "report.html").as_uri()
    with browser_page(1200, 900) as page:
        page.goto(url)
        assert page.locator("#count-pass").get_attribute("data-count") == "2"
        assert page.locator("#count-error").get_attribute("data-count") == "1"
        assert page.locator("#grid tbody tr").count() == 5
        # a cell: dave's gravity item, and its message below the table
        column = page.evaluate("DATA.columns.findIndex(c => c[0] === 'item.gravity')")
        page.locator("#grid tbody tr[data-file='dave.py'] td.cell").nth(column).click()
        assert "(0, -0.98, 0)" in page.locator("#detail").inner_text()
        assert page.locator("#counter svg").count() == 0  # a term's cell: no counterexample drawn
        column = page.evaluate("DATA.columns.findIndex(c => c[0] === 'item.behaviour')")
        page.locator("#grid tbody tr[data-file='dave.py'] td.cell").nth(column).click()
        assert "smallest situation found" in page.locator("#detail").inner_text()
        assert page.locator("#counter svg .ring").count() == 1 and page.locator("#counter svg .arrow-key").count() == 1
        # sorting by score puts the error first
        page.locator("#grid th[data-key=score]").click()
        assert page.locator("#grid tbody tr").first.get_attribute("data-file") in ("bob.py", "erin.py")
        # the 3D view turns when dragged (the animation paused, so only the drag changes it)
        page.locator("#playpause").click()
        canvas = page.locator("canvas[data-file='alice.py']")
        before = canvas.evaluate("c => c.toDataURL()")
        canvas.scroll_into_view_if_needed()
        box = canvas.bounding_box()
        page.mouse.move(box["x"] + 60, box["y"] + 90)
        page.mouse.down()
        page.mouse.move(box["x"] + 160, box["y"] + 60, steps=8)
        page.mouse.up()
        after = canvas.evaluate("c => c.toDataURL()")
        assert after != before
        assert page.locator("canvas[data-file='erin.py']").count() == 0  # an error shows its message instead
        assert "numpy_that_is_not_there" in page.locator("#views").inner_text()
        page.screenshot(path=str(tmp_path / "report.png"), full_page=True)


def test_the_class_report_gives_the_teacher_a_repair_and_the_student_none(tmp_path):
    """Issue 36's smallest repair: one edit of the student's own line that makes the file match the answer key
    everywhere, in the class report only; a student's own check (--html included) never shows it."""
    solution = read(os.path.join(ROOT, "exercises", "solutions", "task4.py"))
    klass = tmp_path / "class"
    klass.mkdir()
    (klass / "twice.py").write_text(solution.replace("acc[i] = f / m", "acc[i] = 2 * f / m"))
    (klass / "literal.py").write_text(solution.replace("-k * (l - l0)", "-300.0 * (l - l0)"))
    # what the search finds, not how fast: a loaded machine (the suite's other workers) can take the 8 s budget
    # before the line is reached (the budget's cost is measured in docs/checker.md)
    slow = {**os.environ, "BIYON_REPAIR_BUDGET": "120"}
    r = biyon("check", "4", str(klass), "--html", "--lang", "en", *folder_flags(), timeout=600, env=slow)
    assert r.returncode == 1, r.stdout + r.stderr
    page = read(klass / "results" / "report.html")
    students = {s["file"]: s for s in data_of(page)["students"]}
    assert "with `1` in place of `2`" in students["twice.py"]["repair"], students["twice.py"]["repair"]
    assert "with `k` in place of `300.0`" in students["literal.py"]["repair"], students["literal.py"]["repair"]
    assert "<div class=repair>twice.py: a hint for the teacher: line" in page
    assert "in place of" not in r.stdout  # the terminal's lines do not give it away
    one = tmp_path / "mine.py"
    one.write_text((klass / "twice.py").read_text())
    r = biyon("check", "4", str(one), "--html", "--json", str(tmp_path / "mine.json"))
    assert r.returncode == 1 and "repair" not in json.loads((tmp_path / "mine.json").read_text())
    assert "in place of" not in read(tmp_path / "mine.report.html")
