"""The live window's background checker: Verdict starts `python -m app.live.verdict TASK FILE OUT.json LANG`, which
checks the file as `biyon check` does (the checker's own sandbox runs it) and writes, at the end and whole, its
items in English (the panel's imgui box) and in LANG (the box drawn as text images, app/window/textbox.py), and
its summary in LANG (the terminal)."""

import json
import os
import subprocess
import sys
import tempfile


class Verdict:
    """`biyon check` on the file, in a background process of low priority (app/live/verdict.py): the checker's own
    sandbox runs the file; the window reads the items, in English and in LANG (`local`), when it is done, the
    terminal gets the full text."""

    def __init__(self, task, path, lang):
        self.task, self.path, self.lang = task, path, lang
        self.proc, self.out, self.items, self.status, self.summary = None, None, [], "not run", None
        self.local = []  # the items in LANG: status, name, message

    def start(self):
        self.stop()
        fd, self.out = tempfile.mkstemp(prefix="biyon-verdict-", suffix=".json")
        os.close(fd)
        os.unlink(self.out)  # verdict.py writes it whole, at the end
        argv = [sys.executable, "-m", "app.live.verdict", str(self.task), self.path, self.out, self.lang]
        argv.append(str(os.getpid()))
        here = os.path.dirname(os.path.abspath(__file__))  # app/live/
        root = os.path.dirname(os.path.dirname(here))  # the folder that holds app/, however it was installed
        env = dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0")
        env["PYTHONPATH"] = root + os.pathsep + env.get("PYTHONPATH", "")
        nice = {"preexec_fn": lambda: os.nice(10)} if os.name == "posix" else {}
        self.proc = subprocess.Popen(
            argv, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, **nice
        )
        self.status = "running"

    @property
    def knot(self):
        """The knot where the shrunk counterexample differs (the window rings it), or None."""
        return next((i["knot"] for i in self.items if i.get("status") == "fail" and "knot" in i), None)

    def poll(self):
        """The terminal's text once the run has ended (None before, and after)."""
        if self.proc is None or self.proc.poll() is None:
            return None
        err = self.proc.stderr.read().decode("utf-8", "replace").strip()
        self.proc.stderr.close()
        self.proc = None
        try:
            with open(self.out, encoding="utf-8") as fh:
                data = json.load(fh)
            os.unlink(self.out)
        except (OSError, ValueError):
            self.status, self.items = "error", [dict(status="error", name="the checker", message=err[-200:] or "?")]
            self.local = self.items
            return f"the checker did not finish: {err[-300:]}"
        self.items, self.status, self.summary = data["english"], data["status"], data["summary"]
        self.local = data["items"]
        return "\n".join(data["lines"])

    def stop(self):
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()  # verdict.py ends its check's sandboxed child, then itself
            try:
                self.proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        if self.proc is not None:
            self.proc.stderr.close()
        self.proc = None
        if self.out and os.path.exists(self.out):
            os.unlink(self.out)


def main(task, path, out, lang):
    from exercises.checker import check, summary_lines

    from ..files.staging import atomic_path

    english = []
    result = check(int(task), path, lang=lang, english=english)
    passed = sum(t["status"] == "pass" for t in result["tests"])
    local = [{key: t[key] for key in ("status", "name", "message")} for t in result["tests"]]
    data = {
        "status": result["status"],
        "english": english,
        "items": local or [dict(status=result["status"], name="", message=result.get("message", ""))],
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
    if len(sys.argv) > 5:  # the window's pid: a window killed with kill -9 stops this check too (as SIGTERM)
        from ..args import die_with_parent

        die_with_parent(int(sys.argv[5]), signal.SIGTERM)
    main(*sys.argv[1:5])
