"""The live window's background checker (app/live.py, Verdict): `python -m app.verdict TASK FILE OUT.json LANG`
checks the file as `biyon check` does and writes, at the end and whole, its items in English (the panel) and its
summary in LANG (the terminal)."""

import json
import os
import sys


def main(task, path, out, lang):
    from exercises.checker import check, summary_lines

    from .files import atomic_path

    english = []
    result = check(int(task), path, lang=lang, english=english)
    passed = sum(t["status"] == "pass" for t in result["tests"])
    data = {
        "status": result["status"],
        "english": english,
        "summary": f"{passed}/{len(result['tests'])} pass" if result["tests"] else result["status"],
        "lines": summary_lines(result, os.path.basename(path), lang),
    }
    with atomic_path(out) as tmp, open(tmp, "w", encoding="utf-8") as fh:
        json.dump(data, fh, ensure_ascii=False)


def _stopped(signum, frame):
    raise SystemExit(143)  # the window stopped this check: the sandbox's own clean-up runs on the way out


if __name__ == "__main__":
    import signal

    signal.signal(signal.SIGTERM, _stopped)
    main(*sys.argv[1:5])
