"""docs/replay.md's sizes and load times: each replay page's size, and how long Debian's Chromium takes from
opening the file to its first frame drawn (the median of --loads loads, each in a fresh page), with the stated
precision (half an int16 step of each axis) of the page's first run.

    .venv/bin/python scripts/replay_load.py out/replay/task8.html [more pages] [--loads 5]
"""

import argparse
import os
import shutil
import statistics
import time


def measure(page, path, loads):
    """(median ms from navigation to the first frame drawn, the first run's precision per axis)."""
    times = []
    for _ in range(loads):
        start = time.perf_counter()
        page.goto("file://" + os.path.abspath(path))
        page.wait_for_function("window.replay && replay.drawn === 0")
        times.append(1000 * (time.perf_counter() - start))
    return statistics.median(times), page.evaluate("replay.precision()")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("pages", nargs="+", metavar="PAGE.html", help="replay pages (biyon render --format html)")
    parser.add_argument("--loads", type=int, default=5, help="loads of each page (default 5)")
    args = parser.parse_args()
    from playwright.sync_api import sync_playwright

    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium, args=["--no-sandbox", "--disable-gpu"])
        page = browser.new_page(viewport={"width": 1100, "height": 750})
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        for path in args.pages:
            ms, precision = measure(page, path, args.loads)
            size = os.path.getsize(path)
            print(f"{path}: {size / 1e6:.3f} MB, first frame in {ms:.0f} ms (median of {args.loads}), "
                  f"precision {', '.join(f'{p:.2g}' for p in precision)}")  # fmt: skip
        browser.close()
    if errors:
        raise SystemExit(f"replay_load: the page's script failed: {errors[0]}")


if __name__ == "__main__":
    main()
