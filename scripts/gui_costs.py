"""What each kind of GGUI drawing costs a window frame on this machine (docs/window.md, the energy chart's cost):
a base frame like the window's (white canvas, 10 circles, the panel's imgui window with 12 lines), then the same
with one more thing: a lines call of N segments (the energy chart's curves are one such call), a second imgui
window of 7 lines (the chart's legend), 7 more lines in the panel's window, a triangles call of 1500 quads.
Rounds of 150 frames each, in turns, each round in a new order; prints each thing's median ms a frame and its
cost over the base.

    DISPLAY=:99 .venv/bin/python scripts/gui_costs.py [--rounds 11] [--size 960x540]
"""

import argparse
import os
import time

os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=11, help="rounds of 150 frames of each kind (default 11)")
    parser.add_argument("--size", default="960x540", help="the window's size (default 960x540, the demo's)")
    args = parser.parse_args()
    width, height = (int(s) for s in args.size.split("x"))

    import numpy as np
    import taichi as ti

    ti.init(arch=ti.cpu, log_level=ti.ERROR, offline_cache=False)
    window = ti.ui.Window("biyon gui costs", (width, height))
    canvas, gui = window.get_canvas(), window.get_gui()
    rng = np.random.default_rng(1)
    knots = ti.Vector.field(2, ti.f32, 10)
    knots.from_numpy(rng.random((10, 2)).astype(np.float32))

    def segments(n):  # a curve across the chart's place, as segment ends, with a colour each
        xs = np.linspace(0.3, 0.9, n + 1)
        pts = np.stack([xs, 0.1 + 0.1 * np.sin(30 * xs)], 1)
        ends, colours = ti.Vector.field(2, ti.f32, 2 * n), ti.Vector.field(3, ti.f32, 2 * n)
        ends.from_numpy(np.stack([pts[:-1], pts[1:]], 1).reshape(-1, 2).astype(np.float32))
        colours.from_numpy(rng.random((2 * n, 3)).astype(np.float32))
        return ends, colours

    lines = {n: segments(n) for n in (100, 300, 600)}
    quad = np.array([[0, 0], [0.002, 0], [0, 0.003], [0.002, 0], [0.002, 0.003], [0, 0.003]])
    tri, tri_c = ti.Vector.field(2, ti.f32, 9000), ti.Vector.field(3, ti.f32, 9000)
    tri.from_numpy((np.repeat(0.7 + 0.2 * rng.random((1500, 2)), 6, 0) + np.tile(quad, (1500, 1))).astype(np.float32))
    tri_c.from_numpy(rng.random((9000, 3)).astype(np.float32))

    def frame(extra):
        canvas.set_background_color((1, 1, 1))
        canvas.circles(knots, radius=0.01, color=(0, 0, 0))
        if "lines" in extra:
            ends, colours = lines[extra["lines"]]
            canvas.lines(ends, width=2.0 / height, per_vertex_color=colours)
        if "triangles" in extra:
            canvas.triangles(tri, per_vertex_color=tri_c)
        with gui.sub_window("panel", 0, 0, 0.27, 1.0) as w:
            for i in range(12):
                w.text(f"line {i} value {3.3 * i:.2f}")
            if "in panel" in extra:
                for i in range(7):
                    w.text(f"legend {i}", color=(0.8, 0.1, 0.1))
        if "window" in extra:
            with gui.sub_window("legend", 0.75, 0.7, 0.24, 0.28) as w:
                for i in range(7):
                    w.text(f"legend {i}")
        window.show()

    kinds = {
        "base": {},
        "lines, 100 segments": {"lines": 100},
        "lines, 300 segments": {"lines": 300},
        "lines, 600 segments": {"lines": 600},
        "a second imgui window, 7 lines": {"window": 1},
        "7 more lines in the panel's window": {"in panel": 1},
        "triangles, 1500 quads": {"triangles": 1},
    }
    for extra in kinds.values():  # warm: every buffer made, every kernel compiled
        for _ in range(20):
            frame(extra)
    ms = {name: [] for name in kinds}
    order = list(kinds)
    for _ in range(args.rounds):
        rng.shuffle(order)  # in a new order each round: a drift of the machine's speed spreads over every kind
        for name in order:
            extra = kinds[name]
            start = time.perf_counter()
            for _ in range(150):
                frame(extra)
            ms[name].append(1000 * (time.perf_counter() - start) / 150)
    base = float(np.median(ms["base"]))
    for name, values in ms.items():
        med = float(np.median(values))
        print(f"{name:36s} {med:6.2f} ms a frame  {med - base:+5.2f} ms  ({100 * (med - base) / base:+4.0f} %)")
    window.destroy()


if __name__ == "__main__":
    main()
