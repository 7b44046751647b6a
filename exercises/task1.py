"""Task 1 (課題1): the polyline and the star.
用語 (terms): 折れ線 polyline, 星形 star, 点 point, 固定点 fixed point (blue), 自由な点 free point (red)

The app draws `position` as a polyline: each point a 7-px square (red free, blue fixed), joined in order.
World to screen: origin at the window centre, y up, 2.4 px per unit (about x ±133, y ±100 are visible).

TODO: replace the handout's two starting points with a five-pointed star drawn as ONE closed polyline of 6 points
(the last point equals the first). Run it:   biyon demo --task 1 --solution exercises/task1.py
Check it:                                     biyon check 1 exercises/task1.py
"""

import taichi as ti

dt = 1.0 / 60.0  # time per frame (s)

# the points (x, y), joined in this order
position = [
    (0.0, 0.0),
    (0.0, 50.0),
]


@ti.kernel
def update(position: ti.template(), velocity: ti.template(), fixed: ti.template()):
    pass  # task 1 only draws: nothing moves
