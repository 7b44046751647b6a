"""Picking and dragging knots, as the handout's helpers do it. Plain functions and a class: no window needed.

2D: a press within 7 px (a 15×15 square) of a knot picks it, the lowest index on a tie.
3D: knots are projected to the screen; the front-most within 7 px is picked, and it moves in the plane
parallel to the screen at its depth. A held knot is pinned (zero velocity, no physics) until released,
then gets back its fixed/free state.
"""

import numpy as np

from sim.setup.topology import FIXED, FREE, HELD

PICK_PX = 7.0


def pick(view, positions, cursor, radius=PICK_PX):
    """Index of the knot under `cursor` (pixels, y up), or None."""
    px = view.project(positions)
    dist = np.max(np.abs(px - np.asarray(cursor, float)), axis=1)  # a square around the cursor
    hits = np.flatnonzero(dist <= radius)
    if len(hits) == 0:
        return None
    if positions.shape[1] == 3:
        depth = view.depth(positions[hits])
        return int(hits[np.lexsort((hits, depth))[0]])  # front-most, then lowest index
    return int(hits[0])


class Grabber:
    """Holds one knot of one or more scenes (a duel drags both) while the left button is down."""

    def __init__(self):
        self.index = None
        self.saved = []  # each scene's pin value before the grab
        self.depth = None

    @property
    def active(self):
        return self.index is not None

    def press(self, scenes, view, cursor):
        x = scenes[0].x.to_numpy()
        i = pick(view, x, cursor)
        if i is None:
            return None
        self.index = i
        self.depth = float(view.depth(x[i : i + 1])[0]) if x.shape[1] == 3 else None
        self.saved = [int(sc.pin[i]) for sc in scenes]
        for sc in scenes:
            sc.set_pin(i, HELD)
        return i

    def move(self, scenes, view, cursor):
        if self.index is None:
            return
        target = view.unproject(cursor, self.depth)
        for sc in scenes:
            sc.place(self.index, [float(c) for c in target])

    def release(self, scenes):
        if self.index is None:
            return
        for sc, value in zip(scenes, self.saved, strict=True):
            sc.set_pin(self.index, value)
        self.index, self.saved, self.depth = None, [], None


def toggle_fixed(scenes, view, cursor):
    """Right click: flip the knot under the cursor between fixed and free; returns its index or None."""
    i = pick(view, scenes[0].x.to_numpy(), cursor)
    if i is not None:
        new = FREE if int(scenes[0].pin[i]) else FIXED
        for sc in scenes:
            sc.set_pin(i, new)
    return i
