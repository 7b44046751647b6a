"""The README's picture of the class report: a small class of task 8 (two correct files, a copy, a wrong g, the
untouched template, a file that does not import), checked with --html, shown in Debian's Chromium.

    .venv/bin/python scripts/report_shot.py media/report.png
"""

import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def task8_files():
    """(the reference solution, the untouched template) of task 8, as text."""
    texts = []
    for parts in (("exercises", "solutions", "task8.py"), ("exercises", "task8.py")):
        with open(os.path.join(ROOT, *parts)) as fh:
            texts.append(fh.read())
    return texts


def main(out):
    from playwright.sync_api import sync_playwright

    solution, template = task8_files()
    with tempfile.TemporaryDirectory() as tmp:
        files = {
            "alice.py": solution,
            "carol.py": re.sub(r"#[^\n]*", "", solution).replace("acc", "accel_total"),
            "dave.py": solution.replace("9.8", "0.98"),
            "bob.py": template,
            "erin.py": "import numpy_that_is_not_there\n",
        }
        for name, text in files.items():
            with open(os.path.join(tmp, name), "w") as fh:
                fh.write(text)
        subprocess.run([sys.executable, "-m", "app", "check", "8", tmp, "--html", "--lang", "en"], cwd=ROOT)
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=["--no-sandbox", "--disable-gpu"])
            page = browser.new_page(viewport={"width": 1100, "height": 1500})
            page.goto("file://" + os.path.join(tmp, "results", "report.html"))
            page.wait_for_timeout(800)
            page.screenshot(path=out)
            browser.close()


if __name__ == "__main__":
    from script_args import words

    main(os.path.abspath((words(__doc__, r".+\.png", "OUT.png", most=1) or ["media/report.png"])[0]))
