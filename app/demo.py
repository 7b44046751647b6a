"""`biyon demo`: the live classroom window (Taichi GGUI; app/window/loop.py, app/window/panel.py). Controls: see
controls.CONTROLS, or press h.

With no display it says so and renders the demo headless instead.
"""

import argparse
import os
import sys

from .args import SETTINGS_EPILOG, UsageError, add_scene_args, compare_pair, input_path, scene_config, scene_settings
from .window.controls import CONTROLS, Controller
from .window.panel import PANEL
from .window.stage import TASKS


def add_parser(sub):
    p = sub.add_parser(
        "demo",
        help="the live window: drag, pin, turn, switch tasks and integrators",
        description="Open the live classroom window.\n\ncontrols:\n" + "\n".join(f"  {k:<16}{v}" for k, v in CONTROLS),
        epilog=SETTINGS_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_scene_args(p)
    p.add_argument("--compare", metavar="A,B", help="integrator duel: two methods side by side")
    p.add_argument("--size", default="960x540", help="window size WxH (default 960x540)")
    p.add_argument(
        "--knots", choices=("squares", "spheres"), default="squares", help="3D knots: 7-px squares or shaded spheres"
    )
    p.add_argument(
        "--solution", metavar="FILE.py", type=input_path, help="run a student's exercise file (its update()) live"
    )
    p.add_argument(
        "--lang", choices=("en", "ja"), help="with --solution: the terminal's messages (default: from the locale)"
    )
    p.add_argument("--paused", action="store_true", help="start paused (space runs)")
    p.add_argument("--frames", type=int, default=0, help="quit after this many frames (0: run until closed)")
    p.add_argument("--stats", metavar="FILE.json", help="write frames per second and switch times here on exit")
    p.add_argument("--screenshot", metavar="FILE.png", help="with --frames: save the last frame as PNG")
    p.add_argument(
        "--keys", default="", metavar="K,K", help="keys pressed as the window opens, as GGUI names them: e,t,t"
    )
    p.add_argument("--out", default="out/demo", help="where the headless fallback renders (default out/demo)")
    p.set_defaults(run=run)


def has_display():
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def run(args):
    from .render import parse_size

    size = parse_size(args.size)
    if args.frames < 0:
        raise UsageError(f"--frames: {args.frames} must be >= 0; allowed: 0 (run until closed) or more")
    stats = None
    if args.stats is not None:
        from .files.paths import check_file

        stats = check_file(args.stats, "--stats", (".json",))
    shot = None
    if args.screenshot is not None:
        from .files.paths import check_file

        if not args.frames:
            raise UsageError("--screenshot: needs --frames N (the frame it saves is the last one)")
        shot = check_file(args.screenshot, "--screenshot", (".png",))
    if args.solution is not None:  # a folder or a missing file is said before a window opens
        from .files.paths import check_input

        args.solution = check_input(args.solution, "--solution", "a student's .py file")
    task = args.task or "1"
    if task not in TASKS:
        raise UsageError(f"--task: {task!r} is not a task; allowed: {', '.join(TASKS)}")
    integrator, compare = args.integrator, None
    if args.compare:  # the same method twice is a duel too (its two scenes stay alike)
        integrator, compare = compare_pair(args.compare, distinct=False)

    # bad settings fail here, before a window opens or the fallback says a word
    first = scene_config(args, default_task=task, integrator=integrator)
    if not has_display():
        return headless_fallback(args, first)
    from .draw.gui import open_window

    settings = scene_settings(args)
    here = os.getcwd()  # where `o` records to: opening the window moves the process into a private folder
    try:
        window = open_window("Biyooooooooon!", size, show=True)
    except RuntimeError as exc:
        raise UsageError(str(exc)) from None
    student = None
    if args.solution:
        from exercises.checker.texts import default_lang

        from .live.student import Student

        arch, precision = settings.get("arch", "auto"), settings.get("precision", "f32")
        student = Student.open(args.solution, task, arch, precision, args.lang or default_lang())
    try:
        panel_px = PANEL[2] * size[0]
        ctl = Controller(task, integrator, args.config, settings, compare, size, student=student, panel_px=panel_px)
        ctl.paused = args.paused
        ctl.recorder.folder = here
        for key in filter(None, args.keys.split(",")):  # as if typed (a screenshot's chart, slow motion)
            ctl.key(key)
        if student:
            student.start_verdict()
        from .window.loop import Window

        return Window(window, ctl, size, args.knots).loop(args.frames, stats, shot)
    finally:
        if student:
            student.close()


def headless_fallback(args, first):
    """No display: the demo's task (or every task when none was named) rendered as GIFs, 180 frames at 30 fps."""
    from sim.setup.presets import HANDOUT

    from . import render

    print(
        f"biyon demo: no display (DISPLAY is not set): rendering the demo headless to {args.out}/ instead",
        file=sys.stderr,
    )
    tasks = [first.task] if args.task is not None else list(HANDOUT)
    configs = [scene_config(args, task=t, integrator=first.integrator) for t in tasks]
    return render.render(configs, args.out, 180, 30.0, (640, 480), ("gif",), args.solution)
