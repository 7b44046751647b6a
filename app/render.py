"""`biyon render`: looping GIFs, MP4 videos and PNG frames of any task with no display (GGUI, show_window=False),
and the interactive HTML replay page (app/replay/), which needs no window at all.

The scene advances with the live view's dt per frame; frames are strided so that a file never asks for more
than 50 fps, and each frame lasts the simulated time it spans (it plays in real time). The files themselves are
written by app/video.py.
"""

import argparse
import math
import os
import sys
import time

from sim.setup.settings import ConfigError

from .args import SETTINGS_EPILOG, UsageError, add_scene_args, compare_pair, input_path, scene_config
from .files.paths import check_file, check_folder
from .video import write_all

MAX_GIF_FPS = 50
MIN_FPS = 0.01  # a GIF frame lasts at most 655.35 s
MAX_FRAMES = 100000


def add_parser(sub):
    p = sub.add_parser(
        "render",
        help="render tasks headless to GIFs (and PNG frames)",
        description="Render a task (or all) headless: DIR/taskN.gif, DIR/taskN.mp4 and DIR/taskN/frame_NNNN.png "
        "by --format.",
        epilog=SETTINGS_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_scene_args(p)
    p.add_argument("--all", action="store_true", help="every handout task, 1..8")
    p.add_argument("--frames", type=int, default=180, help="simulated frames per task (default 180 = 3 s)")
    p.add_argument("--fps", type=float, default=30.0, help="frame rate, at most 50 (default 30)")
    p.add_argument("--size", default="640x480", help="image size WxH (default 640x480)")
    p.add_argument(
        "--format",
        default="gif",
        metavar="gif|mp4|png|html",
        help="what to write, one or several joined by commas: gif (DIR/taskN.gif), mp4 (DIR/taskN.mp4, H.264), "
        "png (every frame, DIR/taskN/frame_NNNN.png), html (DIR/taskN.html, the interactive replay); default gif",
    )
    p.add_argument(
        "--compare",
        metavar="A,B",
        help="with --format html: two integrators replayed side by side, their energies on one chart",
    )
    p.add_argument(
        "--solution", metavar="FILE.py", type=input_path, help="render a student's exercise file (with --task)"
    )
    p.add_argument("--out", default="out", metavar="DIR", help="output folder (default out/)")
    p.set_defaults(run=run)


def parse_size(text):
    try:
        w, h = (int(s) for s in text.lower().split("x"))
    except ValueError:
        raise UsageError(
            f"--size: {text[:80]!r} must be WxH; allowed: WxH, 16..4096 pixels each, e.g. 640x480"
        ) from None
    if not (16 <= w <= 4096 and 16 <= h <= 4096):
        raise UsageError(f"--size: {text[:80]!r} is out of range; allowed: WxH, 16..4096 pixels each")
    return w, h


def stride_for(fps, dt):
    """Simulated frames per GIF frame: as close to `fps` as possible, never above MAX_GIF_FPS."""
    return max(1, math.ceil(1.0 / (min(fps, MAX_GIF_FPS) * dt) - 1e-9))


def render_task(cfg, frames, fps, size, window, progress=None, student=None, knot_style="squares"):
    """Simulate and draw; returns (list of RGB frames, GIF frame duration in ms). Raises Diverged."""
    from sim.facade.run import check
    from sim.facade.scene import Scene

    from .draw.drawing import Drawing
    from .draw.gui import frame_rgb
    from .draw.view import view_for

    if student:  # app/live/student.py
        cfg = student.configure(cfg)
        scene = student.scene(cfg, blocking=True)  # every frame is the file's: wait for each
    else:
        scene = Scene(cfg)
    drawing = Drawing(scene, view_for(cfg, size), knot_style=knot_style)
    stride = stride_for(fps, cfg.dt)
    images = []
    for f in range(frames + 1):
        if f:
            scene.advance(1)
            check(scene)
        if f % stride == 0:
            drawing.draw(window)
            images.append(frame_rgb(window))
        if progress:
            progress(1)
    return images, 1000.0 * stride * cfg.dt


FORMATS = ("gif", "mp4", "png", "html")


def parse_formats(text):
    """`gif`, `mp4,png`, ...: the formats in FORMATS order, or a UsageError naming the bad one."""
    names = [t.strip().lower() for t in str(text).split(",")]
    for name in names:
        if name not in FORMATS:
            raise UsageError(
                f"--format: {name[:40]!r} is not a format; allowed: gif, mp4, png, html, or several joined by commas"
            )
    return tuple(f for f in FORMATS if f in names)


def check_outputs(out, tasks, formats):
    """The output folder and every file the render will replace, checked before any frame is drawn."""
    out = check_folder(out, "--out")
    for task in tasks:
        for ext in (e for e in ("gif", "mp4", "html") if e in formats):
            path = os.path.join(out, f"task{task}.{ext}")
            if os.path.lexists(path):
                check_file(path, "--out", (f".{ext}",))
        folder = os.path.join(out, f"task{task}")
        if "png" in formats and os.path.lexists(folder) and not os.path.isdir(folder):
            raise ConfigError(
                f"--out: {folder[:80]!r} is a file where the PNG frames' folder goes; allowed: a folder there, or none"
            )
    index = os.path.join(out, "index.html")
    if "html" in formats and len(tasks) > 1 and os.path.lexists(index):
        check_file(index, "--out", (".html",))
    return out


def run(args):
    from sim.setup.presets import HANDOUT

    if args.frames < 0:
        raise UsageError(f"--frames: {args.frames} must be >= 0; allowed: 0..{MAX_FRAMES}")
    if args.frames > MAX_FRAMES:
        raise UsageError(f"--frames: {args.frames} is too many; allowed: 0..{MAX_FRAMES}")
    if not (MIN_FPS <= args.fps <= 1000 and math.isfinite(args.fps)):
        raise UsageError(
            f"--fps: {args.fps:g} is out of range; allowed: {MIN_FPS}..1000 (a GIF frame lasts at most 655 s, "
            f"and GIFs are capped at {MAX_GIF_FPS} fps)"
        )
    size = parse_size(args.size)
    formats = parse_formats(args.format)
    if args.all == (args.task is not None):
        raise UsageError("--task/--all: give exactly one; allowed: --task N (1..8, drape) or --all")
    if args.solution and args.all:
        raise UsageError("--solution renders one task: give --task N")
    if args.solution is not None:
        from .files.paths import check_input

        args.solution = check_input(args.solution, "--solution", "a student's .py file")
    compare = parse_compare(args.compare, formats)
    if args.solution and "html" in formats:
        raise UsageError("--format html: not with --solution; allowed: gif, mp4, png for a student's file")
    tasks = list(HANDOUT) if args.all else [args.task]
    configs = [scene_config(args, task=task) for task in tasks]
    return render(configs, args.out, args.frames, args.fps, size, formats, args.solution, compare)


def parse_compare(text, formats):
    """None, or the two integrators of --compare A,B (a page's side by side runs)."""
    if text is None:
        return None
    names = compare_pair(text)
    if "html" not in formats:
        raise UsageError("--compare: only with --format html; allowed: --format html --compare A,B")
    return names


def html_page(cfg, frames, compare=None):
    """The replay page of a config: its trace (or the two integrators' of --compare), packed (app/replay/)."""
    import dataclasses

    from sim.facade.scene import Scene

    from .replay.pack import scene_facts
    from .replay.page import render as page
    from .trace import record

    configs = [dataclasses.replace(cfg, integrator=name) for name in compare] if compare else [cfg]
    traces = []
    for c in configs:  # in a duel a method that blows up is the lesson: its run ends at its last good frame
        scene = Scene(c)
        data = record(scene, frames, keep_diverged=bool(compare))
        scene.destroy()
        label = c.integrator + (f" (diverged at t = {data['t'][-1]:.3g} s)" if "diverged" in data else "")
        traces.append((label, data))
    return page(scene_facts(cfg), traces)


def render(configs, out_dir, frames, fps, size, formats=("gif",), solution_path=None, compare=None):
    """Render each config's frames (and pages), then write them in each format into out_dir, all or nothing."""
    from .draw.gui import open_window

    out = check_outputs(out_dir, [c.task for c in configs], formats)
    start = time.perf_counter()
    pages = {}
    if "html" in formats:
        pages = {f"task{cfg.task}.html": html_page(cfg, frames, compare) for cfg in configs}
        if len(configs) > 1:  # --all: an index that links every task's page (docs/course-ci.yml publishes it)
            from .replay.page import index

            pages["index.html"] = index([(cfg.task, f"task{cfg.task}.html") for cfg in configs])
    results = [([], 0.0)] * len(configs)
    if set(formats) - {"html"}:
        try:
            window = open_window("biyon render", size, show=False)
        except RuntimeError as exc:
            raise UsageError(str(exc)) from None
        student = None
        if solution_path:
            from .live.student import Student

            student = Student.open(solution_path, configs[0].task, configs[0].arch, configs[0].precision)
        try:
            results = _render_all(configs, frames, fps, size, window, student)
        finally:
            if student:
                student.close()
    write_all(out, configs, results, formats, pages)
    count = sum(len(images) for images, _ in results) or len(configs) * (frames + 1)  # images, else pages' frames
    videos = [f"task{c.task}.{e}" for c in configs for e in formats if e in ("gif", "mp4")]
    names = ", ".join(videos + list(pages))
    if "png" in formats:
        names = ", ".join(filter(None, [names, "PNG frames"]))
    print(
        f"biyon render: {count} frames of {len(configs)} task(s) in {time.perf_counter() - start:.1f} s "
        f"-> {out_dir}/ ({names})",
        file=sys.stderr,
    )
    return 0


def _render_all(configs, frames, fps, size, window, student=None):
    """Render every config before writing anything, so a divergence leaves nothing half done."""
    total = len(configs) * (frames + 1)
    results = []
    if sys.stderr.isatty():
        from rich.progress import Progress

        with Progress(transient=True) as bar:
            job = bar.add_task("rendering", total=total)
            for cfg in configs:
                bar.update(job, description=f"task {cfg.task}")
                results.append(render_task(cfg, frames, fps, size, window, lambda n: bar.advance(job, n), student))
    else:
        results = [render_task(cfg, frames, fps, size, window, student=student) for cfg in configs]
    return results
