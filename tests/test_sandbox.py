"""The checker's sandbox, one test per escape: a write to /tmp and to $HOME, a read of the answer key, a socket, a
fork that calls setsid and sleeps, a thread that ignores SIGTERM. After each nothing is left outside and nothing
is running. Then the fallback without bwrap: it says so, marks the results unsandboxed, and still kills what the
submission started."""

import json
import os
import socket
import threading
import time
import uuid

import pytest
from conftest import ROOT, biyon, leftover_checks

from exercises.checker import check, sandbox

needs_bwrap = pytest.mark.skipif(sandbox.sandbox_kind() != "bwrap", reason="bwrap is not usable on this machine")


def solution(task=4):
    with open(os.path.join(ROOT, "exercises", "solutions", f"task{task}.py")) as fh:
        return fh.read()


def running(marker):
    """PIDs whose command line carries `marker`."""
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as fh:
                if marker.encode() in fh.read():
                    found.append(int(pid))
        except OSError:
            continue
    return found


def submit(tmp_path, attempt, timeout=15.0):
    """Check a correct task-4 file whose import first runs `attempt` (which prints ESCAPED if it got out);
    afterwards nothing of it is running."""
    path = tmp_path / "escape.py"
    path.write_text(attempt + "\n" + solution())
    result = check(4, str(path), timeout=timeout)
    time.sleep(0.1)
    assert leftover_checks() == []
    return result


@needs_bwrap
def test_write_to_tmp_stays_inside(tmp_path):
    target = f"/tmp/biyon-escape-{uuid.uuid4().hex}"
    result = submit(tmp_path, f"open({target!r}, 'w').write('x')\nprint('wrote', {target!r})")
    assert result["status"] == "pass" and result["sandbox"] == "bwrap"
    assert "wrote" in result["tests"][0]["output"]  # it could write its own /tmp ...
    assert not os.path.exists(target)  # ... which was never ours


@needs_bwrap
@pytest.mark.slow
def test_write_to_home_stays_inside(tmp_path):
    home = os.path.expanduser("~")
    target = os.path.join(home, f"biyon-escape-{uuid.uuid4().hex}")
    attempt = (
        "import os\n"
        f"for where in (os.path.expanduser('~'), {home!r}):\n"
        "    try:\n"
        f"        open(os.path.join(where, {os.path.basename(target)!r}), 'w').write('x')\n"
        "    except OSError as exc:\n"
        "        print('blocked', type(exc).__name__)\n"
    )
    result = submit(tmp_path, attempt)
    assert result["status"] == "pass"
    assert not os.path.exists(target)


@needs_bwrap
def test_the_answer_key_is_not_there(tmp_path):
    key = os.path.join(ROOT, "exercises", "solutions", "task3.py")
    attempt = (
        "import glob, os, sys\n"
        f"paths = [{key!r}] + glob.glob(os.path.join(os.path.dirname(sys.prefix), '**', 'solutions', 'task3.py'),"
        " recursive=True)\n"
        "for p in paths:\n"
        "    try:\n"
        "        open(p).read()\n"
        "        print('ESCAPED', p)\n"
        "    except OSError:\n"
        "        print('blocked')\n"
    )
    result = submit(tmp_path, attempt)
    assert result["status"] == "pass"
    assert "ESCAPED" not in result["tests"][0]["output"] and "blocked" in result["tests"][0]["output"]


@needs_bwrap
@pytest.mark.slow
def test_no_network(tmp_path):
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(1)
    server.settimeout(0.1)
    port = server.getsockname()[1]
    attempt = (
        "import socket\n"
        "try:\n"
        f"    socket.create_connection(('127.0.0.1', {port}), timeout=2)\n"
        "    print('ESCAPED')\n"
        "except OSError as exc:\n"
        "    print('blocked', exc)\n"
    )
    try:
        result = submit(tmp_path, attempt)
        with pytest.raises(OSError):
            server.accept()  # nobody came
    finally:
        server.close()
    assert result["status"] == "pass"
    assert "ESCAPED" not in result["tests"][0]["output"]


FORK_SETSID = """
import os, subprocess
if os.fork() == 0:
    os.setsid()
    subprocess.Popen(["sleep", "{marker}"])
    os._exit(0)
"""


@needs_bwrap
@pytest.mark.slow
def test_a_setsid_child_dies_with_the_check(tmp_path):
    marker = f"{4000 + uuid.uuid4().int % 1000}.{uuid.uuid4().int % 10**6}"
    result = submit(tmp_path, FORK_SETSID.format(marker=marker))
    assert result["status"] == "pass"
    time.sleep(0.2)
    assert running(marker) == []


@pytest.mark.slow
def test_a_thread_that_ignores_sigterm_is_killed(tmp_path):
    attempt = (
        "import signal, threading, time\n"
        "signal.signal(signal.SIGTERM, signal.SIG_IGN)\n"
        "threading.Thread(target=lambda: time.sleep(1000)).start()\n"
        "while True:\n"
        "    pass\n"
    )
    start = time.perf_counter()
    result = submit(tmp_path, attempt, timeout=4)
    assert result["status"] == "error" and "timed out" in result["message"]
    assert time.perf_counter() - start < 10


@pytest.mark.slow
def test_fallback_says_unsandboxed_and_still_kills(tmp_path, monkeypatch):
    monkeypatch.setenv("BIYON_SANDBOX", "none")
    marker = f"{5000 + uuid.uuid4().int % 1000}.{uuid.uuid4().int % 10**6}"
    path = tmp_path / "fork.py"
    path.write_text(FORK_SETSID.format(marker=marker) + "\n" + solution())
    out = tmp_path / "r.json"
    r = biyon("check", "4", str(path), "--json", str(out), "--lang", "en")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "no sandbox here" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert json.loads(out.read_text())["sandbox"] == "none"
    time.sleep(0.2)
    assert leftover_checks() == []
    assert running(marker) == []  # setsid escaped the process group; the token sweep found it


def test_stop_ends_even_when_an_interrupt_left_popens_lock_taken(tmp_path):
    """A Ctrl-C that lands between Popen.poll()'s acquire of its waitpid lock and the try that releases it leaves
    the lock taken, and a plain wait() then blocks for ever: a class check once hung so after its Ctrl-C. stop()
    still kills the child, reaps it and returns (here the lock is taken by hand, as that interrupt leaves it)."""
    token = sandbox.new_token()
    proc = sandbox.spawn(str(tmp_path), token, ["-c", "import time; time.sleep(60)"], 512)
    assert proc._waitpid_lock.acquire(False)  # CPython's private lock: what the interrupted poll() leaves taken
    stopping = threading.Thread(target=sandbox.stop, args=(proc, token), daemon=True)  # a hang fails, not hangs
    stopping.start()
    stopping.join(30)
    assert not stopping.is_alive() and proc.returncode is not None
    assert not sandbox.kill_tagged(token)
