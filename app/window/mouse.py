"""The window's mouse, in pixels with y up: the left button drags a knot (held still while dragged, as the
handout's helpers do it: app/window/grab.py); the right button toggles a knot fixed with a click, or turns the 3D view
with a drag that starts off the knots."""

from .grab import Grabber, pick, toggle_fixed

CLICK_PX = 3.0  # a right press and release closer than this is a click (toggle), further a drag (turn)


class Mouse:
    def __init__(self):
        self.grabber = Grabber()
        self.cursor = (0.0, 0.0)  # where the left button last was: a held knot follows it every frame
        self._right = None  # (press pixel, knot under it or None, last pixel)

    def left_press(self, scenes, view, px):
        self.cursor = px
        self.grabber.press(scenes, view, px)

    def left_move(self, scenes, view, px):
        self.cursor = px
        self.grabber.move(scenes, view, px)

    def hold(self, scenes, view):
        """A held knot stays under the cursor, even while the mouse does not move."""
        if self.grabber.active:
            self.grabber.move(scenes, view, self.cursor)

    def release(self, scenes):
        self.grabber.release(scenes)

    def right_press(self, scenes, view, px):
        self._right = (px, pick(view, scenes[0].x.to_numpy(), px), px)

    def right_move(self, scenes, view, px):
        if self._right is None:
            return
        start, on_knot, last = self._right
        if on_knot is None and scenes[0].cfg.dim == 3 and hasattr(view, "turn"):
            view.turn(px[0] - last[0], px[1] - last[1])
        self._right = (start, on_knot, px)

    def right_release(self, scenes, view, px):
        if self._right is None:
            return
        start, on_knot, _ = self._right
        self._right = None
        if on_knot is not None and max(abs(px[0] - start[0]), abs(px[1] - start[1])) <= CLICK_PX:
            toggle_fixed(scenes, view, start)
