"""Views: world to pixel mappings of the original helpers, and the trackball. Plain NumPy, no window:
the drawing, the picker and the tests all use these.

Pixels here are (px, py) with the origin at the bottom-left and y up, as GGUI's image buffer has them.
"""

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass
class View2D:
    """Origin at the window centre, y up, 2.4 px per world unit (the 2D helper)."""

    width: int = 640
    height: int = 480
    scale: float = 2.4

    def project(self, points):
        """World (N, 2) to pixels (N, 2)."""
        p = np.asarray(points, dtype=float).reshape(-1, 2)
        return np.stack([self.width / 2 + self.scale * p[:, 0], self.height / 2 + self.scale * p[:, 1]], axis=1)

    def unproject(self, pixel, depth=None):
        px, py = pixel
        return np.array([(px - self.width / 2) / self.scale, (py - self.height / 2) / self.scale])


def rotation(axis, angle):
    """3×3 rotation by `angle` (radians) about `axis` (Rodrigues)."""
    axis = np.asarray(axis, dtype=float)
    n = np.linalg.norm(axis)
    if n == 0.0 or angle == 0.0:
        return np.eye(3)
    x, y, z = axis / n
    k = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


@dataclass
class View3D:
    """The 3D helper's camera (40° vertical field of view, eye (6, 2, 20), looking at the origin, y up) and the
    net's display rotation: the view turns, not the physics."""

    width: int = 640
    height: int = 480
    eye: tuple = (6.0, 2.0, 20.0)
    target: tuple = (0.0, 0.0, 0.0)
    up: tuple = (0.0, 1.0, 0.0)
    fov: float = 40.0
    rot: np.ndarray = field(default_factory=lambda: np.eye(3))

    def basis(self):
        eye, target = np.asarray(self.eye, float), np.asarray(self.target, float)
        f = target - eye
        f /= np.linalg.norm(f)
        s = np.cross(f, np.asarray(self.up, float))
        s /= np.linalg.norm(s)
        return eye, s, np.cross(s, f), f  # eye, right, up, forward

    def to_camera(self, points):
        """World (N, 3) to camera coordinates (right, up, depth) after the display rotation."""
        eye, s, u, f = self.basis()
        d = np.asarray(points, float).reshape(-1, 3) @ self.rot.T - eye
        return np.stack([d @ s, d @ u, d @ f], axis=1)

    def project(self, points):
        """World (N, 3) to pixels (N, 2); points behind the eye get NaN."""
        c = self.to_camera(points)
        t = math.tan(math.radians(self.fov) / 2)
        depth = np.where(c[:, 2] > 1e-9, c[:, 2], np.nan)
        px = self.width / 2 + c[:, 0] / (depth * t) * (self.height / 2)
        py = self.height / 2 + c[:, 1] / (depth * t) * (self.height / 2)
        return np.stack([px, py], axis=1)

    def depth(self, points):
        return self.to_camera(points)[:, 2]

    def unproject(self, pixel, depth):
        """The world point at camera depth `depth` under pixel (px, py) (inverse display rotation applied)."""
        eye, s, u, f = self.basis()
        t = math.tan(math.radians(self.fov) / 2)
        cx = (pixel[0] - self.width / 2) / (self.height / 2) * t * depth
        cy = (pixel[1] - self.height / 2) / (self.height / 2) * t * depth
        world = eye + cx * s + cy * u + depth * f
        return self.rot.T @ world

    def turn(self, dx, dy):
        """Trackball: a drag of (dx, dy) pixels (y up) turns about the screen axis (-dy, dx, 0) by 2π × drag
        length / window size; a drag across the whole window is one full turn."""
        nx, ny = dx / self.width, dy / self.height
        length = math.hypot(nx, ny)
        if length == 0.0:
            return
        _, s, u, _ = self.basis()
        axis = -ny * s + nx * u  # the handout's (dy, dx, 0) with its y down
        self.rot = rotation(axis, 2 * math.pi * length) @ self.rot


EYES = {"drape": (0.0, 0.6, 2.6)}  # scenes beyond the handout, framed for their size


def view_for(cfg, size=(640, 480)):
    if cfg.dim == 2:
        return View2D(*size)
    return View3D(*size, eye=EYES.get(cfg.task, View3D.eye))
