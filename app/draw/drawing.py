"""Drawing a scene with Taichi GGUI, the same whether a window shows it or not.

The original helpers' look: white background, black lines between structural neighbours, knots as 7-px
squares, red free and blue fixed, in 2D and 3D alike (3D: projected by the view and drawn on the canvas over the
GGUI scene, so they keep their size at any depth; `knot_style="spheres"` draws shaded world-size spheres instead).
2D draws on the canvas; 3D draws its lines in a GGUI scene with the view's camera.
Vertex buffers are filled by kernels straight from the scene's fields (no NumPy round trip per frame).
"""

import numpy as np
import taichi as ti

from sim import runtime
from sim.frontend import data_oriented
from sim.setup import topology
from sim.step import plan as plans

from .colours import BLACK, BLUE, DUEL, RED, WHITE  # noqa: F401 (their names here too)
from .view import View3D

KNOT_PX = 7.0
KNOT_STYLES = ("squares", "spheres")
SURFACE_KNOTS = 1024
# a surface is drawn through at most this many knots a side: lavapipe's cost grows with the vertices
# (docs/window.md), and a 64² mesh of a smooth cloth looks like the 128² one
SURFACE_GRID = 64
CLOTH = ((0.22, 0.72, 0.52), (1.0, 0.33, 0.52))
BALL = (0.5, 0.42, 0.8)


@data_oriented
class Drawing:
    """Draws `drawn` (a Scene, or anything with fields x, pin and a cfg) into a window with `view` (View2D or
    View3D)."""

    def __init__(self, drawn, view, line_color=BLACK, knot_style="squares"):
        self.drawn, self.view, self.cfg = drawn, view, drawn.cfg
        self.knot_style = knot_style
        n, self.dim = self.cfg.knots, self.cfg.dim
        self.line_color = line_color
        self.small = plans.small(n)  # the per-frame copies run serially (sim/step/plan.py)
        self.surface = self.dim == 3 and n > SURFACE_KNOTS  # a large cloth is drawn as a shaded surface
        pairs = topology.structural_lines(self.cfg).astype(np.int32).ravel()
        fs = self.fields = runtime.FieldSet()  # one SNode tree, freed by destroy()
        self.indices = fs.scalar(ti.i32, max(len(pairs), 2))
        self.has_lines = len(pairs) > 0
        self.squares_3d = self.dim == 3 and not self.surface and knot_style == "squares"
        if self.dim == 2 or self.squares_3d:
            # Two triangles per knot, free knots first, then fixed ones on top (the star's closing point lies
            # on point 0): each pass collapses the other kind's squares to a point.
            self.screen = fs.vector(2, ti.f32, n)  # canvas coordinates [0, 1]² of each knot
            self.squares = fs.vector(2, ti.f32, 12 * n)
            self.square_colors = fs.vector(3, ti.f32, 12 * n)
        if self.dim == 2:
            self.verts = self.screen
        else:
            drawn = n
            if self.surface:
                rows, cols = (_every(m, SURFACE_GRID) for m in self.cfg.size)
                self.grid, drawn = (len(rows), len(cols)), len(rows) * len(cols)
                knot_of = (rows[:, None] * self.cfg.size[1] + cols[None, :]).ravel()
                self.knot_of = fs.scalar(ti.i32, drawn)  # the knot each drawn vertex shows
                self.triangles = fs.scalar(ti.i32, 6 * (len(rows) - 1) * (len(cols) - 1))
                # given, not left to GGUI: its own normals pass costs lavapipe several ms a frame
                self.normals = fs.vector(3, ti.f32, drawn)
            self.verts = fs.vector(3, ti.f32, drawn)  # rotated world positions
            self.colors = fs.vector(3, ti.f32, drawn)
            if self.surface:
                if self.cfg.sphere:  # a mesh, not a particle: GGUI's particle impostor hides cloth lying on it
                    self._ball_unit, ball_triangles = _sphere_mesh()
                    self._ball_rot = None  # the view rotation the uploaded sphere was turned by
                    self.ball_verts = fs.vector(3, ti.f32, len(self._ball_unit))
                    self.ball_normals = fs.vector(3, ti.f32, len(self._ball_unit))
                    self.ball_triangles = fs.scalar(ti.i32, len(ball_triangles))
        fs.finalize()
        if len(pairs):
            self.indices.from_numpy(pairs)
        if self.dim == 3 and self.surface:
            self.knot_of.from_numpy(knot_of.astype(np.int32))
            self.triangles.from_numpy(_triangles(*self.grid))
            self.colors.from_numpy(_checker(*self.grid))  # squares 4 drawn vertices wide: crisp when interpolated
            if self.cfg.sphere:
                self.ball_triangles.from_numpy(ball_triangles)

    def destroy(self):
        self.fields.destroy()

    @ti.kernel
    def _fill2d(self, src: ti.template(), sx: ti.f32, sy: ti.f32, ox: ti.f32, oy: ti.f32, hx: ti.f32, hy: ti.f32):
        """Each knot's square around src[i]·(sx, sy) + (ox, oy) (canvas coordinates), half-sizes hx, hy."""
        ti.loop_config(serialize=self.small)  # a parallel loop's thread wake-up costs more than a small scene
        for i in range(self.cfg.knots):
            p = src[i]
            c = ti.Vector([p[0] * sx + ox, p[1] * sy + oy], ti.f32)
            self.screen[i] = c
            fixed = self.drawn.pin[i] != 0
            for layer in ti.static(range(2)):  # 0: free (red), 1: fixed (blue)
                base = 6 * (layer * self.cfg.knots + i)
                show = ti.static(1.0) if fixed == (layer == 1) else ti.static(0.0)
                for t in ti.static(range(6)):
                    corner = ti.static(((-1, -1), (1, -1), (1, 1), (-1, -1), (1, 1), (-1, 1))[t])
                    self.squares[base + t] = c + show * ti.Vector([corner[0] * hx, corner[1] * hy])
                    self.square_colors[base + t] = ti.Vector(BLUE if layer else RED)

    @ti.kernel
    def _fill3d(self, rot: ti.types.matrix(3, 3, ti.f32), pivot: ti.types.vector(3, ti.f32)):
        """The knots turned by the view's rotation `rot` about `pivot` (arguments: written into fields from Python,
        each of their components would be a launch of its own, every frame)."""
        ti.loop_config(serialize=self.small)
        for i in range(self.verts.shape[0]):
            k = i
            if ti.static(self.surface):
                k = self.knot_of[i]
            self.verts[i] = rot @ (ti.cast(self.drawn.x[k], ti.f32) - pivot) + pivot
            if ti.static(not self.surface):
                self.colors[i] = ti.Vector(RED) if self.drawn.pin[k] == 0 else ti.Vector(BLUE)
        if ti.static(self.surface):
            ni, nj = ti.static(self.grid)
            for r, q in ti.ndrange(ni, nj):  # the surface normal from the neighbours across (one-sided at edges)
                i = r * nj + q
                du = self.verts[ti.min(r + 1, ni - 1) * nj + q] - self.verts[ti.max(r - 1, 0) * nj + q]
                dv = self.verts[r * nj + ti.min(q + 1, nj - 1)] - self.verts[r * nj + ti.max(q - 1, 0)]
                self.normals[i] = du.cross(dv).normalized(1e-12)

    def draw(self, window):
        draw_all(window, [self])

    def add(self, canvas, scene):
        """Queue this drawing's lines and knots (scene: the GGUI 3D scene, for a net)."""
        v = self.view
        w, h = v.width, v.height
        if self.dim == 2:
            self._fill2d(self.drawn.x, v.scale / w, v.scale / h, v.cx / w, 0.5, KNOT_PX / 2 / w, KNOT_PX / 2 / h)
            if self.has_lines:
                canvas.lines(self.verts, width=1.2 / h, indices=self.indices, color=self.line_color)
            canvas.triangles(self.squares, per_vertex_color=self.square_colors)
            return
        self._fill3d(ti.Matrix(v.rot.astype(np.float32).tolist()), ti.Vector([float(c) for c in v.target]))
        if self.surface:
            scene.mesh(
                self.verts, indices=self.triangles, normals=self.normals, per_vertex_color=self.colors, two_sided=True
            )
            if self.cfg.sphere:
                if not np.array_equal(v.rot, self._ball_rot):  # upload only when the view has turned
                    self._ball_rot = v.rot.copy()
                    cx, cy, cz, r = self.cfg.sphere
                    normals = self._ball_unit @ v.rot.T
                    self.ball_normals.from_numpy(normals.astype(np.float32))
                    # a shade smaller than the contact sphere, so the cloth resting on it stays in front
                    centre = v.turned([cx, cy, cz])[0]
                    self.ball_verts.from_numpy((0.98 * r * normals + centre).astype(np.float32))
                scene.mesh(self.ball_verts, indices=self.ball_triangles, normals=self.ball_normals, color=BALL)
            return
        scene.lines(self.verts, width=1.0, indices=self.indices, color=self.line_color)
        if self.squares_3d:  # drawn by add_overlay, after the scene, on top of it
            return
        depth = float(np.linalg.norm(np.asarray(v.eye) - np.asarray(v.target)))
        scene.particles(self.verts, radius=_radius_for_pixels(v, KNOT_PX, depth), per_vertex_color=self.colors)

    def add_overlay(self, canvas):
        """3D knots as constant-size squares at their projections (after canvas.scene: on top of the 3D view)."""
        if not self.squares_3d:
            return
        v = self.view
        px = v.project(self.drawn.x.to_numpy())
        px = np.where(np.isfinite(px), px, -1e4)  # behind the eye: off the canvas
        self.screen.from_numpy((px / [v.width, v.height]).astype(np.float32))
        self._fill2d(self.screen, 1.0, 1.0, 0.0, 0.0, KNOT_PX / 2 / v.width, KNOT_PX / 2 / v.height)
        canvas.triangles(self.squares, per_vertex_color=self.square_colors)


_camera = {}


def draw_all(window, drawings):
    """One frame: white background, then every drawing (a duel draws two) with the first one's view."""
    canvas = window.get_canvas()
    canvas.set_background_color(WHITE)
    view = drawings[0].view
    scene = None
    if drawings[0].dim == 3:
        scene = window.get_scene()
        cam = _camera.setdefault("camera", ti.ui.Camera())
        cam.position(*view.eye)
        cam.lookat(*view.lookat())
        cam.up(*view.up)
        cam.fov(view.fov)
        scene.set_camera(cam)
        if drawings[0].surface:
            scene.point_light(pos=(0, 1, 2), color=WHITE)
            scene.ambient_light((0.5, 0.5, 0.5))
        else:
            scene.ambient_light(WHITE)  # flat colours, as the helper's unlit GL points and lines
    for d in drawings:
        d.add(canvas, scene)
    if scene is not None:
        canvas.scene(scene)
        for d in drawings:
            d.add_overlay(canvas)


def _triangles(ni, nj):
    """Two triangles per quad of the net, as knot indices."""
    i, j = np.meshgrid(np.arange(ni - 1), np.arange(nj - 1), indexing="ij")
    a, b, c, d = i * nj + j, (i + 1) * nj + j, i * nj + j + 1, (i + 1) * nj + j + 1
    return np.stack([a, b, c, d, c, b], axis=-1).astype(np.int32).ravel()


def _every(m, most):
    """At most `most` indices of 0 .. m - 1, evenly strided, first and last included."""
    stride = -(-(m - 1) // (most - 1)) if m > most else 1
    return np.unique(np.append(np.arange(0, m, stride), m - 1))


def _sphere_mesh(rings=24, segments=48):
    """A unit UV sphere: (vertices (V, 3), triangle indices)."""
    theta = np.linspace(0.0, np.pi, rings + 1)[:, None]
    phi = np.linspace(0.0, 2.0 * np.pi, segments + 1)[None, :]
    unit = np.stack(
        [np.sin(theta) * np.cos(phi), np.cos(theta) * np.ones_like(phi), np.sin(theta) * np.sin(phi)], axis=-1
    ).reshape(-1, 3)
    return unit, _triangles(rings + 1, segments + 1)


def _checker(ni, nj):
    i, j = np.meshgrid(np.arange(ni), np.arange(nj), indexing="ij")
    pick = ((i // 4 + j // 4) % 2).ravel()
    return np.asarray(CLOTH, np.float32)[pick]


def _radius_for_pixels(view: View3D, px, depth):
    """World radius that covers about `px` pixels across at camera distance `depth`."""
    import math

    per_unit = view.height / (2 * depth * math.tan(math.radians(view.fov) / 2))
    return 0.5 * px / per_unit


RING_PX, RING_SEGMENTS = 11.0, 24
ORANGE = (0.85, 0.28, 0.06)  # the checker's "your file" colour (app/report/counterexample.py)


class Ring:
    """An orange ring around one knot: where the checker's shrunk counterexample says the file differs."""

    def __init__(self):
        self.fields = runtime.FieldSet()
        self.verts = self.fields.vector(2, ti.f32, 2 * RING_SEGMENTS)  # segment pairs, canvas coordinates
        self.fields.finalize()
        a = np.linspace(0.0, 2 * np.pi, RING_SEGMENTS + 1)
        circle = np.stack([np.cos(a), np.sin(a)], axis=1)
        self.unit = np.stack([circle[:-1], circle[1:]], axis=1).reshape(-1, 2)

    def add(self, canvas, view, point):
        """Queue the ring around world `point` (the window's view projects it, as it does the knots)."""
        px = view.project(np.asarray(point, float)[None])[0]
        if not np.all(np.isfinite(px)):
            return None
        ring = (px + RING_PX * self.unit) / [view.width, view.height]
        self.verts.from_numpy(ring.astype(np.float32))
        canvas.lines(self.verts, width=2.0 / view.height, color=ORANGE)
        return px

    def destroy(self):
        self.fields.destroy()
