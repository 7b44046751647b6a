"""The drape's contact figures of docs/window.md: the preset's 128² cloth advanced 600 frames (10 s) in f32, with
its friction (μ = 0.5) and with `friction=0`; prints the share of knots within 5 cm of the sphere and the
centroid's height for each.

    .venv/bin/python scripts/drape_contact.py [--frames 600]
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main(frames):
    from sim import build
    from sim.facade.scene import Scene

    for friction in ("0.5", "0"):
        sc = Scene(build("drape", settings=dict(friction=friction, precision="f32", arch="cpu")))
        sc.advance(frames)
        x = sc.state()[0].astype(np.float64)
        centre, radius = np.array(sc.cfg.sphere[:3]), sc.cfg.sphere[3]
        near = np.abs(np.linalg.norm(x - centre, axis=1) - radius) < 0.05
        print(
            f"friction {friction}: {100 * near.mean():.0f} % of the knots within 5 cm of the sphere, "
            f"centroid at y = {x[:, 1].mean():.2f} after {frames} frames"
        )


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=600, help="frames to advance (default 600: 10 s)")
    main(parser.parse_args().frames)
