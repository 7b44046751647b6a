"""The README's picture of the replay page: task 8's page (two seconds, semi-implicit Euler against RK4), at its
middle frame, turned a little by a drag, springs coloured by stretch, in Debian's Chromium.

    .venv/bin/python scripts/replay_shot.py media/replay.png
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", metavar="OUT.png", help="where the picture goes")
    args = parser.parse_args()
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp:
        command = ["render", "--task", "8", "--format", "html", "--frames", "120", "--out", tmp]
        subprocess.run([sys.executable, "-m", "app", *command, "--compare", "semi-implicit-euler,rk4"], check=True)
        chromium = shutil.which("chromium") or shutil.which("chromium-browser")
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=chromium, args=["--no-sandbox", "--disable-gpu"])
            page = browser.new_page(viewport={"width": 1300, "height": 560})
            page.goto("file://" + os.path.join(tmp, "task8.html"))
            page.evaluate("replay.setFrame(Math.floor(replay.count / 2))")
            box = page.locator("#view0").bounding_box()
            page.mouse.move(box["x"] + 200, box["y"] + 200)
            page.mouse.down()
            page.mouse.move(box["x"] + 230, box["y"] + 190, steps=4)
            page.mouse.up()
            page.locator("#stretch").check()
            page.screenshot(path=args.out)
            browser.close()


if __name__ == "__main__":
    main()
