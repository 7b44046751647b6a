"""A student's file running live (app/live/student.py, app/live/child.py): in a sandboxed child, with the same fields,
mouse and drawing as the reference scene; a save reloads it from the current state, a broken save keeps the last good
file, a stuck update() never blocks a frame, and nothing the file does leaves its sandbox."""

import os
import time
import uuid

import numpy as np
import pytest
from conftest import ROOT, biyon, leftover_checks, scene, tier

from app.live.child import FRAME_S
from app.live.scene import LiveScene
from app.live.student import Student
from app.window.controls import Controller
from exercises.checker import sandbox
from sim import ConfigError, build

SOL = os.path.join(ROOT, "exercises", "solutions")
F64 = {"precision": "f64", "arch": "cpu"}


def solution(task):
    with open(os.path.join(SOL, f"task{task}.py")) as fh:
        return fh.read()


def controller(path, task):
    """The window's controller on a student's file; no background checker after a save (its own test has it)."""
    student = Student.open(str(path), str(task), "cpu", "f64", verdicts=False)
    return Controller(str(task), settings=F64, student=student), student


def save(path, text):
    """Write the file as an editor does, with a modification time that is surely new."""
    path.write_text(text)
    later = time.time_ns() + 10**9
    os.utime(path, ns=(later, later))


def until(ctl, done, seconds=60.0):
    """Run window frames until done() holds; the longest frame (s)."""
    longest, end = 0.0, time.perf_counter() + seconds
    while not done():
        assert time.perf_counter() < end, f"not done within {seconds} s: {ctl.student.line!r} {ctl.banner!r}"
        start = time.perf_counter()
        ctl.step()
        longest = max(longest, time.perf_counter() - start)
        time.sleep(0.005)
    return longest


@pytest.mark.parametrize("task", tier([6, 8], {6}))
def test_reference_solution_runs_like_the_scene(task):
    student = Student.open(os.path.join(SOL, f"task{task}.py"), str(task), "cpu", "f64")
    try:
        cfg = student.configure(build(str(task), settings=F64))
        live, ref = student.scene(cfg, blocking=True), scene(task)
        live.advance(60)
        ref.advance(60)
        np.testing.assert_allclose(live.state()[0], ref.state()[0], atol=1e-9)
        assert live.frame == 60 and student.stats()["frames"] == 60
    finally:
        student.close()
    assert leftover_checks() == []


def test_a_taken_frames_sums_and_copy_are_the_states_whatever_changed_it():
    """A live frame comes in one launch (Scene.take): x and v, the copy that save() asked for, and the sums that
    health() and energy() read until the state changes. After random frames, drags, pins, set states, resets,
    new constants and restores, they are what a fresh measurement of the state gives, and restore() brings back
    the state that save() saw."""
    student = Student.open(os.path.join(SOL, "task6.py"), "6", "cpu", "f64", verdicts=False)
    rng = np.random.default_rng(6)
    try:
        sc = student.scene(student.configure(build("6", settings=F64)), blocking=True)
        for _ in range(60):
            op, i = rng.integers(7), int(rng.integers(sc.n))
            x, v = sc.state()
            if op == 0:
                sc.save()
                sc.advance(int(rng.integers(1, 3)))
            elif op == 1:
                sc.place(i, x[i] + rng.normal(size=x.shape[1]) * 0.3)
            elif op == 2:
                sc.set_pin(i, int(rng.choice([0, 1])))
            elif op == 3:
                sc.set_state(x + rng.normal(size=x.shape) * 0.2, v + rng.normal(size=v.shape))
            elif op == 4:
                sc.reset()
            elif op == 5:
                sc.set_params(k=float(rng.uniform(100, 2000)))
            else:  # a frame, then back: the state before it; a restore with no frame since save() keeps it
                sc.save()
                if rng.integers(2):
                    sc.advance(1)
                sc.restore()
                np.testing.assert_array_equal(np.concatenate(sc.state()), np.concatenate((x, v)))
            fresh = super(LiveScene, sc).measure()
            assert sc.health() == fresh[:2] and sc.energy() == pytest.approx(fresh[2], rel=1e-12, abs=1e-12), op
    finally:
        student.close()


@pytest.mark.slow
def test_controller_runs_a_solution_and_duels_the_answer_key(tmp_path):
    ctl, student = controller(os.path.join(SOL, "task6.py"), 6)
    try:
        ctl.key("Right")
        assert ctl.task == "6"  # a student's file stays on its task
        ctl.key("c")
        assert isinstance(ctl.scenes[0], LiveScene) and not isinstance(ctl.scenes[1], LiveScene)
        until(ctl, lambda: ctl.scenes[0].frame >= 30)
        assert ctl.distance() < 1e-9 and ctl.scenes[1].frame == ctl.scenes[0].frame
    finally:
        student.close()


@pytest.mark.slow  # the everyday tier keeps the reload, the stuck file and the sandbox
def test_a_held_knot_stays_still_with_the_file(tmp_path):
    """fixed = 2 from the mouse: the knot stays where the cursor holds it while the file's update() runs."""
    ctl, student = controller(os.path.join(SOL, "task8.py"), 8)
    try:
        sc = ctl.scenes[0]
        ctl.left_press(ctl.view.project(sc.state()[0][55:56])[0])
        i = ctl.mouse.grabber.index  # the knot under the cursor nearest the eye
        assert i is not None and sc.pin.to_numpy()[i] == 2
        until(ctl, lambda: sc.frame >= 1)  # the knot is at the cursor (it may lie a little off the knot)
        held = sc.state()[0][i].copy()
        until(ctl, lambda: sc.frame >= 20)
        np.testing.assert_allclose(sc.state()[0][i], held, atol=1e-9)
        assert np.abs(sc.state()[0] - scene(8).state()[0]).max() > 1e-2  # the rest moved
    finally:
        student.close()


def test_a_raising_update_pauses_with_a_banner(tmp_path):
    path = tmp_path / "bad.py"
    path.write_text("def update(position, velocity, fixed):\n    raise ValueError('oops')\n")
    ctl, student = controller(path, 4)
    try:
        until(ctl, lambda: ctl.banner)
        assert ctl.paused and "update() raised ValueError: oops" in ctl.banner and "line 2" in ctl.banner
    finally:
        student.close()


def test_broken_solution_is_one_line(tmp_path):
    path = tmp_path / "broken.py"
    path.write_text("def update(:\n")
    with pytest.raises(ConfigError, match="does not load: SyntaxError"):
        Student.open(str(path), "4", "cpu", "f64")
    with pytest.raises(ConfigError, match="does not exist"):
        Student.open(str(tmp_path / "none.py"), "4", "cpu", "f64")
    with pytest.raises(ConfigError, match="is a folder, not a file"):
        Student.open(str(tmp_path), "4", "cpu", "f64")
    assert leftover_checks() == []


NAN = "import numpy\ndef update(position, velocity, fixed):\n    position.from_numpy(numpy.full((6, 2), numpy.nan))\n"
STILL = "def update(position, velocity, fixed):\n    pass\n"  # a save that stops all motion


def test_a_save_reloads_from_the_current_state_and_a_broken_one_keeps_the_last(tmp_path):
    path = tmp_path / "mine.py"
    path.write_text(solution(4))
    ctl, student = controller(path, 4)
    try:
        sc = ctl.scenes[0]
        until(ctl, lambda: sc.frame >= 10)
        save(path, STILL)
        until(ctl, lambda: student.reloads)
        assert student.reloads[-1]["ok"] and sc.frame >= 10  # nothing reset
        frozen = sc.state()[0].copy()
        until(ctl, lambda: sc.frame >= 20)
        np.testing.assert_allclose(sc.state()[0], frozen)  # the new file's behaviour: nothing moves
        assert not np.allclose(frozen, scene(4).state()[0])  # ... from where the old one had taken it

        for broken, says in (
            ("def update(:\n", "does not load: SyntaxError"),
            (NAN, "NaN"),
            ("def update(position, velocity, fixed):\n    raise KeyError('x')\n", "raised KeyError"),
        ):  # fmt: skip
            count = len(student.reloads)
            save(path, broken)
            until(ctl, lambda c=count: len(student.reloads) > c)
            assert not student.reloads[-1]["ok"] and says in student.line, student.line
            start = sc.frame
            until(ctl, lambda s=start: sc.frame >= s + 5)  # the last good file keeps running
            assert ctl.banner is None
        save(path, solution(4))
        until(ctl, lambda: len(student.reloads) == 5)
        assert student.reloads[-1]["ok"] and student.line.startswith("reloaded")
        start, frame = sc.state()[0].copy(), sc.frame
        until(ctl, lambda: sc.frame >= frame + 10)
        assert not np.allclose(sc.state()[0], start)  # it moves again
    finally:
        student.close()
    assert leftover_checks() == []


STUCK = """
calls = 0


def update(position, velocity, fixed):
    global calls
    calls += 1
    while calls > 12:  # a loop that never ends, after a few good frames
        pass
"""


def test_a_stuck_update_never_blocks_a_frame_and_a_save_recovers(tmp_path):
    path = tmp_path / "stuck.py"
    path.write_text(STUCK)
    ctl, student = controller(path, 4)
    try:
        until(ctl, lambda: ctl.scenes[0].frame >= 10)  # compiled and running
        longest = until(ctl, lambda: ctl.banner, seconds=FRAME_S + 30)
        assert longest < 0.5, longest  # each frame went on while the child worked
        assert f"update() did not return within {FRAME_S:g} s" in ctl.banner and ctl.paused
        assert student.link.child is None
        save(path, solution(4))
        until(ctl, lambda: ctl.banner is None and not ctl.paused)  # the fixed file takes over
        start = ctl.scenes[0].frame
        until(ctl, lambda: ctl.scenes[0].frame >= start + 5)
    finally:
        student.close()
    assert leftover_checks() == []


@pytest.mark.slow  # the everyday tier keeps the reload, the stuck file and the sandbox
def test_the_sliders_replace_the_files_constants(tmp_path):
    """k from the panel becomes the file's k (a recompile in a new child): the motion follows the reference's."""
    ctl, student = controller(os.path.join(SOL, "task4.py"), 4)
    try:
        ctl.set("k", 1200.0)
        until(ctl, lambda: student.reloads)
        assert student.reloads[-1] == {**student.reloads[-1], "ok": True, "reason": "constants"}
        assert student.overrides == {"k": 1200.0}
        ctl.reset()
        ref = scene(4, k=1200.0)
        until(ctl, lambda: ctl.scenes[0].frame >= 30)
        ref.advance(ctl.scenes[0].frame)
        np.testing.assert_allclose(ctl.scenes[0].state()[0], ref.state()[0], atol=1e-6)
    finally:
        student.close()


@pytest.mark.slow  # the everyday tier keeps the reload, the stuck file and the sandbox
def test_the_verdict_is_in_english_for_the_panel_and_in_lang_for_the_terminal(tmp_path, capsys):
    """The untouched template: the background checker's items in English (the panel's font has no Japanese) and
    in Japanese (the box drawn as text), and its summary in Japanese on the terminal."""
    student = Student.open(os.path.join(ROOT, "exercises", "task4.py"), "4", "cpu", "f64", lang="ja")
    try:
        student.start_verdict()
        assert student.verdict.status == "running"
        end = time.perf_counter() + 120
        while student.verdict.status == "running":
            assert time.perf_counter() < end
            student.poll()
            time.sleep(0.05)
    finally:
        student.close()
    items = student.verdict.items
    assert student.verdict.status == "fail" and items, items
    assert all(i["short"].isascii() and i["short"] for i in items), items  # the panel's names
    first = next(i for i in items if i["status"] != "pass")
    assert first["message"].isascii() and "not done yet" in first["message"], first
    local = student.verdict.local  # the same items in Japanese, for the box drawn as text (app/window/textbox.py)
    assert [i["status"] for i in local] == [i["status"] for i in items], (local, items)
    assert all(any(ord(ch) > 0x3000 for ch in i["name"] + i["message"]) for i in local), local
    said = capsys.readouterr().out
    assert "task4.py" in said and any(ord(ch) > 0x3000 for ch in said), said


@pytest.mark.skipif(sandbox.sandbox_kind() != "bwrap", reason="bwrap is not usable on this machine")
def test_a_hostile_file_run_live_is_contained(tmp_path):
    """The checker's escapes, run by the window: writes to $HOME and /tmp, a socket, a setsid fork, a read of
    the answer key. The file runs (its update() is the solution's); nothing of it is outside or left running."""
    mark = uuid.uuid4().hex
    home = os.path.expanduser("~")
    key = os.path.join(SOL, "task3.py")
    attempt = f"""
import os, socket, subprocess
for where in (os.path.expanduser("~"), {home!r}, "/tmp"):
    try:
        open(os.path.join(where, "biyon-live-{mark}"), "w").write("x")
    except OSError:
        pass
try:
    socket.create_connection(("1.1.1.1", 53), timeout=1)
    print("ESCAPED net")
except OSError:
    print("blocked net")
try:
    open({key!r}).read()
    print("ESCAPED key")
except OSError:
    print("blocked key")
if os.fork() == 0:
    os.setsid()
    subprocess.Popen(["sleep", "777.{int(mark[:6], 16)}"])
    os._exit(0)
"""
    path = tmp_path / "hostile.py"
    path.write_text(attempt + solution(4))
    ctl, student = controller(path, 4)
    try:
        until(ctl, lambda: ctl.scenes[0].frame >= 5)
        log = open(student.link.child.log).read()
        assert "blocked net" in log and "blocked key" in log and "ESCAPED" not in log, log
    finally:
        student.close()
    time.sleep(0.2)
    assert not os.path.exists(os.path.join(home, f"biyon-live-{mark}"))
    assert not os.path.exists(f"/tmp/biyon-live-{mark}")
    assert leftover_checks() == []


@pytest.mark.slow
def test_render_a_solution(tmp_path):
    r = biyon(
        "render", "--task", "8", "--solution", os.path.join(SOL, "task8.py"), "--frames", "10", "--out", str(tmp_path)
    )
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "task8.gif").stat().st_size > 1000
