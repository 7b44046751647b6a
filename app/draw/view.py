"""Views: world to pixel mappings of the original helpers, and the trackball. Plain NumPy, no window:
the drawing, the picker and the tests all use these.

Pixels here are (px, py) with the origin at the bottom-left and y up, as GGUI's image buffer has them. `left` is
how many pixels the panel covers on the window's left: a view centres its scene in the rest (the free area).
"""

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass
class View2D:
    """Origin at the free area's centre, y up, 2.4 px per world unit (the 2D helper)."""

    width: int = 640
    height: int = 480
    scale: float = 2.4
    left: float = 0.0

    @property
    def cx(self):
        return self.left + (self.width - self.left) / 2

    def project(self, points):
        """World (N, 2) to pixels (N, 2)."""
        p = np.asarray(points, dtype=float).reshape(-1, 2)
        return np.stack([self.cx + self.scale * p[:, 0], self.height / 2 + self.scale * p[:, 1]], axis=1)

    def unproject(self, pixel, depth=None):
        px, py = pixel
        return np.array([(px - self.cx) / self.scale, (py - self.height / 2) / self.scale])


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
    net's display rotation about `target`: the view turns, not the physics."""

    width: int = 640
    height: int = 480
    eye: tuple = (6.0, 2.0, 20.0)
    target: tuple = (0.0, 0.0, 0.0)
    up: tuple = (0.0, 1.0, 0.0)
    fov: float = 40.0
    rot: np.ndarray = field(default_factory=lambda: np.eye(3))
    left: float = 0.0

    def lookat(self):
        """Where the camera looks so that `target` lands on the free area's centre, left/2 pixels right of the
        window's (GGUI's camera has a centred frustum: the view direction turns left instead)."""
        eye, target = np.asarray(self.eye, float), np.asarray(self.target, float)
        f = target - eye
        dist = np.linalg.norm(f)
        f /= dist
        if not self.left:
            return target
        s = np.cross(f, np.asarray(self.up, float))
        s /= np.linalg.norm(s)
        a = math.atan(self.left / 2 / (self.height / 2) * math.tan(math.radians(self.fov) / 2))
        return eye + dist * (math.cos(a) * f - math.sin(a) * s)

    def basis(self):
        eye = np.asarray(self.eye, float)
        f = self.lookat() - eye
        f /= np.linalg.norm(f)
        s = np.cross(f, np.asarray(self.up, float))
        s /= np.linalg.norm(s)
        return eye, s, np.cross(s, f), f  # eye, right, up, forward

    def to_camera(self, points):
        """World (N, 3) to camera coordinates (right, up, depth) after the display rotation."""
        eye, s, u, f = self.basis()
        d = self.turned(points) - eye
        return np.stack([d @ s, d @ u, d @ f], axis=1)

    def turned(self, points):
        """World (N, 3) after the display rotation about the target (what the drawing shows)."""
        pivot = np.asarray(self.target, float)
        return (np.asarray(points, float).reshape(-1, 3) - pivot) @ self.rot.T + pivot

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
        pivot = np.asarray(self.target, float)
        return self.rot.T @ (world - pivot) + pivot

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


LOOK = {"drape": (0.0, 0.6, 2.6)}  # the direction a scene is seen from (the handout's: its eye (6, 2, 20))
MARGIN = 1.05  # the framed sphere's radius, times this, fills the free area's smaller half-angle at first
FILL = 0.85  # ... then the camera comes closer until the farthest framed point is at 85 % of the way to an edge
SAG = 0.4  # a pinned net under gravity hangs about a third of its width below its start (task 8: 3.1 of 9)


def view_for(cfg, size=(640, 480), left=0.0, rot=None):
    """The scene's view for a window of `size` whose left `left` pixels the panel covers. 3D: the handout's
    camera direction and field of view, aimed at and distanced to frame every knot from the start to where a
    hanging net sags (half its width below its start) and any sphere, in the free area."""
    if cfg.dim == 2:
        return View2D(*size, left=left)
    points = _extent(cfg)
    centre = (points.min(axis=0) + points.max(axis=0)) / 2
    radius = float(np.linalg.norm(points - centre, axis=1).max())
    w, h = size[0] - left, size[1]
    t = math.tan(math.radians(View3D.fov) / 2)
    half = min(math.atan(t), math.atan(w / h * t))  # the free area's smaller half-angle
    direction = np.asarray(LOOK.get(cfg.task, View3D.eye), float)
    direction /= np.linalg.norm(direction)
    distance = MARGIN * radius / math.sin(half)  # the bounding sphere fits: then come closer while all fits
    for _ in range(3):
        view = View3D(*size, eye=tuple(centre + distance * direction), target=tuple(centre), left=left)
        px = view.project(points)
        span = np.nanmax(np.abs(px - [left + w / 2, h / 2]), axis=0) / [w / 2, h / 2]
        distance *= max(span.max() / FILL, 1e-3) if np.all(np.isfinite(px)) else 1.5
    view = View3D(*size, eye=tuple(centre + distance * direction), target=tuple(centre), left=left)
    if rot is not None:
        view.rot = rot
    return view


def _extent(cfg):
    """The points to frame: every knot's start, the same knots SAG × the net's width lower (where a hanging net
    reaches), and the contact sphere's extremes."""
    from sim.setup import topology

    x = topology.start_positions(cfg)
    lo, hi = x.min(axis=0), x.max(axis=0)
    points = [x, x - np.array([0.0, SAG * max(hi[0] - lo[0], hi[2] - lo[2]), 0.0])]
    if cfg.sphere:
        c, r = np.asarray(cfg.sphere[:3]), cfg.sphere[3]
        points.append(c + r * np.vstack([np.eye(3), -np.eye(3)]))
    return np.vstack(points)
