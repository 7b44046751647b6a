"""The checker on a set of student files it has not seen (docs/checker.md): each file of a manifest checked as
`biyon check` checks it (sandboxed, its own seed), and what the checker said written beside what the file's author
says is wrong with it, for a reader to judge whether the message names the cause or locates it.

    .venv/bin/python scripts/heldout.py MANIFEST.json [--out RESULTS.json] [--jobs 2]

The manifest is a list of {"file" (relative to the manifest), "task", "expect": "wrong" | "correct", "mistake",
"locus", "situation"}. Printed: the files that pass while wrong or fail while correct, the time per check, and
for every wrong file its failing items (RESULTS.json holds them all).
"""

import argparse
import json
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("manifest")
    p.add_argument("--out", default=None, help="default: results.json beside the manifest")
    p.add_argument("--jobs", type=int, default=2)
    args = p.parse_args(argv)
    from exercises.checker import check

    base = os.path.dirname(os.path.abspath(args.manifest))
    with open(args.manifest, encoding="utf-8") as fh:
        entries = json.load(fh)

    def one(e):
        start = time.perf_counter()
        result = check(int(e["task"]), os.path.join(base, e["file"]), lang="en")
        failing = [(t["id"], t["cause"], t["message"]) for t in result["tests"] if t["status"] != "pass"]
        return {**e, "status": result["status"], "failing": failing, "seconds": time.perf_counter() - start}

    start = time.perf_counter()
    with ThreadPoolExecutor(args.jobs) as pool:
        rows = list(pool.map(one, entries))
    wall = time.perf_counter() - start
    out = args.out or os.path.join(base, "results.json")
    with open(out, "w", encoding="utf-8") as fh:
        json.dump(rows, fh, ensure_ascii=False, indent=1)
    wrong = [r for r in rows if r["expect"] == "wrong"]
    correct = [r for r in rows if r["expect"] == "correct"]
    passed_wrong = [r["file"] for r in wrong if r["status"] == "pass"]
    failed_correct = [r["file"] for r in correct if r["status"] != "pass"]
    times = sorted(r["seconds"] for r in rows)
    print(f"{len(rows)} files ({len(wrong)} wrong, {len(correct)} correct) in {wall:.0f} s, {args.jobs} at a time")
    print(f"wrong files that pass: {len(passed_wrong)} {passed_wrong}")
    print(f"correct files that fail: {len(failed_correct)} {failed_correct}")
    print(f"seconds per check: median {times[len(times) // 2]:.1f}, max {times[-1]:.1f}")
    for r in wrong:
        print(f"\n== {r['file']} (task {r['task']}): {r['mistake']}")
        for item, cause, message in r["failing"]:
            print(f"   {item} [{cause}] {message}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
