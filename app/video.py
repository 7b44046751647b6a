"""The render's files: a looping GIF with one palette, an MP4 (H.264 in yuv420p, odd sizes padded to even ones,
so that it plays in PowerPoint, Keynote and browsers; ffmpeg comes inside the imageio-ffmpeg wheel) checked
whole, and PNG frames; a task's set staged and moved in together.
"""

import os

from .files.staging import Staged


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


def write_all(out, configs, results, formats=("gif",), pages=None):
    """Every file (and PNG folder) staged beside `out`, then moved in together: the old set or the new set.
    pages: {name: HTML text}, the replay pages (and their index) of the html format."""
    import imageio.v3 as iio

    with Staged(out) as stage:
        for name, text in (pages or {}).items():
            with open(stage.path(name), "w", encoding="utf-8") as fh:
                fh.write(text)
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
