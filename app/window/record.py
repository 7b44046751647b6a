"""Recording the window (the `o` key): the frames as drawn (the scene, a drag, the duel, the arrows and the chart:
the canvas, not the imgui panel) to an MP4 in H.264 as `render` writes it (app/video.py), in the current folder.
ffmpeg encodes in its own process while the window runs; stopping (the key again, or closing the window) ends
the file, checks it whole and renames it into place (app/files/staging.py): a recording cut short leaves no
half file."""

import contextlib
import os
import time

import numpy as np


class Recorder:
    def __init__(self, folder=None):
        self.folder = folder or os.getcwd()  # the folder the command ran in (the window moves out of it)
        self.path, self.frames, self.last, self._writer, self._stack = None, 0, None, None, None
        self.error, self.saved = None, []  # the paths written so far

    @property
    def on(self):
        return self._stack is not None

    def start(self, task, fps):
        from ..files.staging import atomic_path

        stem = os.path.join(self.folder, f"biyon-task{task}-{time.strftime('%Y%m%d-%H%M%S')}")
        self.path, n = f"{stem}.mp4", 1
        while os.path.exists(self.path) or self.path in self.saved:  # two in one second: numbered
            n += 1
            self.path = f"{stem}-{n}.mp4"
        self.fps, self.frames, self.error, self._size = fps, 0, None, None
        self._stack = contextlib.ExitStack()
        self._tmp = self._stack.enter_context(atomic_path(self.path))  # ffmpeg starts with the first frame

    def add(self, image):
        """One frame as drawn, (H, W, 3) uint8; odd sizes padded as app/video.py pads them."""
        import imageio_ffmpeg

        h, w = image.shape[:2]
        if self._writer is None:
            self._size = (w + w % 2, h + h % 2)
            self._writer = imageio_ffmpeg.write_frames(
                self._tmp,
                self._size,
                fps=self.fps,
                codec="libx264",
                pix_fmt_out="yuv420p",
                macro_block_size=2,
                quality=None,
                output_params=["-crf", "20", "-preset", "veryfast", "-movflags", "+faststart", "-f", "mp4"],
                ffmpeg_log_level="quiet",
            )
            self._writer.send(None)
        pad = ((0, h % 2), (0, w % 2), (0, 0))
        self._writer.send(np.ascontiguousarray(np.pad(image[..., :3], pad, mode="edge")))
        self.frames += 1

    def stop(self):
        """End the file and move it into place; the path written, or None (no frame, or ffmpeg failed)."""
        from ..video import mp4_whole

        writer, stack, self._writer, self._stack = self._writer, self._stack, None, None
        if stack is None:
            return None
        try:
            if writer is None:
                raise OSError("no frame was recorded")
            writer.close()
            if not mp4_whole(self._tmp):
                raise OSError("ffmpeg could not write the video")
        except (OSError, ValueError) as exc:
            self.error = f"not saved: {exc}"
            with contextlib.suppress(BaseException):
                stack.__exit__(type(exc), exc, exc.__traceback__)  # the staged file goes
            return None
        stack.close()  # renamed into place
        self.last = self.path
        self.saved.append(self.path)
        return self.path
