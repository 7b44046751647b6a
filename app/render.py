"""`biyon render`: looping GIFs, MP4 videos and PNG frames of any task with no display (GGUI, show_window=False).

The scene advances with the live view's dt per frame; frames are strided so that a file never asks for more
than 50 fps, and each frame lasts the simulated time it spans (it plays in real time). MP4 is H.264 in yuv420p,
odd sizes padded to even ones, so that it plays in PowerPoint, Keynote and browsers (ffmpeg comes inside the
imageio-ffmpeg wheel).
"""

import argparse
import math
import os
import sys
import time

from sim.setup.settings import ConfigError

from .args import SETTINGS_EPILOG, UsageError, add_scene_args, input_path, scene_config
from .files.paths import check_file, check_folder
from .files.staging import Staged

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
        metavar="gif|mp4|png",
        help="what to write, one or several joined by commas: gif (DIR/taskN.gif), mp4 (DIR/taskN.mp4, H.264), "
        "png (every frame, DIR/taskN/frame_NNNN.png); default gif",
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

    from .draw.drawing import Drawing, frame_rgb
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


FORMATS = ("gif", "mp4", "png")


def parse_formats(text):
    """`gif`, `mp4,png`, ...: the formats in FORMATS order, or a UsageError naming the bad one."""
    names = [t.strip().lower() for t in str(text).split(",")]
    for name in names:
        if name not in FORMATS:
            raise UsageError(
                f"--format: {name[:40]!r} is not a format; allowed: gif, mp4, png, or several joined by commas"
            )
    return tuple(f for f in FORMATS if f in names)


def check_outputs(out, tasks, formats):
    """The output folder and every file the render will replace, checked before any frame is drawn."""
    out = check_folder(out, "--out")
    for task in tasks:
        for ext in (e for e in ("gif", "mp4") if e in formats):
            path = os.path.join(out, f"task{task}.{ext}")
            if os.path.lexists(path):
                check_file(path, "--out", (f".{ext}",))
        folder = os.path.join(out, f"task{task}")
        if "png" in formats and os.path.lexists(folder) and not os.path.isdir(folder):
            raise ConfigError(
                f"--out: {folder[:80]!r} is a file where the PNG frames' folder goes; allowed: a folder there, or none"
            )
    return out


def write_mp4(path, images, fps):
    """H.264 in yuv420p (what slides and browsers play): odd sizes padded by repeating the last row or column."""
    import imageio_ffmpeg
    import numpy as np

    h, w = images[0].shape[:2]
    pad = ((0, h % 2), (0, w % 2), (0, 0))
    writer = imageio_ffmpeg.write_frames(
        path,
        (w + w % 2, h + h % 2),
        fps=fps,
        codec="libx264",
        pix_fmt_out="yuv420p",
        macro_block_size=2,
        quality=None,
        # veryfast: faster than the default preset, at little cost in size on flat colours (docs/performance.md)
        output_params=["-crf", "20", "-preset", "veryfast", "-movflags", "+faststart", "-f", "mp4"],
        ffmpeg_log_level="quiet",  # its failure is said in one line of ours (_ffmpeg_failed)
    )
    try:
        writer.send(None)  # start ffmpeg
        try:
            for img in images:
                writer.send(np.ascontiguousarray(np.pad(img[..., :3], pad, mode="edge")))
        finally:
            writer.close()
    except (OSError, ValueError) as exc:  # ffmpeg ended early: its pipe broke
        raise _ffmpeg_failed(path) from exc
    if not mp4_whole(path):  # imageio_ffmpeg does not look at ffmpeg's exit: a failed trailer goes unsaid
        raise _ffmpeg_failed(path)


def _ffmpeg_failed(path):
    """Why ffmpeg could not write `path`: a full disk (where little is free now), else ffmpeg itself."""
    import errno

    from .files.paths import free_bytes

    free = free_bytes(os.path.dirname(path))
    if free is not None and free < 1 << 20:
        return OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), path)
    return OSError(errno.EIO, "ffmpeg could not write the video", path)


def mp4_whole(path):
    """Whether `path` is an MP4 whose top-level boxes are whole (ftyp, moov and mdat, ending at its end)."""
    import struct

    try:
        size = os.path.getsize(path)
        seen, at = set(), 0
        with open(path, "rb") as fh:
            while at < size:
                fh.seek(at)
                head = fh.read(16)
                if len(head) < 8:
                    return False
                length, kind = struct.unpack(">I4s", head[:8])
                if length == 1 and len(head) == 16:
                    length = struct.unpack(">Q", head[8:16])[0]
                elif length == 0:
                    length = size - at
                if length < 8:
                    return False
                seen.add(kind)
                at += length
    except OSError:
        return False
    return at == size and {b"ftyp", b"moov", b"mdat"} <= seen


def write_gif(path, images, duration):
    """A looping GIF whose frames share one palette, mapped without dithering: a median cut of a few frames side by
    side, which is each colour exactly where the frames have at most 256 (the nets' flat colours), and steady
    from frame to frame where they have more (the drape's shading). Per-frame palettes cost several times as
    long to write (docs/performance.md)."""
    import numpy as np
    from PIL import Image

    sample = np.concatenate([img[..., :3] for img in images[:: max(1, len(images) // 4)]], axis=0)
    palette = Image.fromarray(np.ascontiguousarray(sample)).quantize(256, method=Image.Quantize.MEDIANCUT)
    frames = [
        Image.fromarray(np.ascontiguousarray(img[..., :3])).quantize(palette=palette, dither=Image.Dither.NONE)
        for img in images
    ]
    frames[0].save(path, format="GIF", save_all=True, append_images=frames[1:], duration=duration, loop=0)


def write_all(out, configs, results, formats=("gif",)):
    """Every file (and PNG folder) staged beside `out`, then moved in together: the old set or the new set."""
    import imageio.v3 as iio

    with Staged(out) as stage:
        for cfg, (images, duration) in zip(configs, results, strict=True):
            if "gif" in formats:
                write_gif(stage.path(f"task{cfg.task}.gif"), images, duration)
            if "mp4" in formats:
                write_mp4(stage.path(f"task{cfg.task}.mp4"), images, 1000.0 / duration)
            if "png" in formats:
                for i, img in enumerate(images):
                    iio.imwrite(stage.path(f"task{cfg.task}/frame_{i:04d}.png"), img)
                stage.whole(f"task{cfg.task}")
        stage.commit()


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
    tasks = list(HANDOUT) if args.all else [args.task]
    configs = [scene_config(args, task=task) for task in tasks]
    return render(configs, args.out, args.frames, args.fps, size, formats, args.solution)


def render(configs, out_dir, frames, fps, size, formats=("gif",), solution_path=None):
    """Render each config's frames, then write them in each format into out_dir, all or nothing."""
    from .draw.drawing import open_window

    out = check_outputs(out_dir, [c.task for c in configs], formats)
    try:
        window = open_window("biyon render", size, show=False)
    except RuntimeError as exc:
        raise UsageError(str(exc)) from None

    start = time.perf_counter()
    student = None
    if solution_path:
        from .live.student import Student

        student = Student.open(solution_path, configs[0].task, configs[0].arch, configs[0].precision)
    try:
        results = _render_all(configs, frames, fps, size, window, student)
    finally:
        if student:
            student.close()
    write_all(out, configs, results, formats)
    count = sum(len(images) for images, _ in results)
    names = ", ".join(f"task{c.task}.{ext}" for c in configs for ext in formats if ext != "png")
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
